// Checks handpick-monitor foxglove with the official @foxglove/ws-protocol client: connects,
// waits for the expected channels, subscribes to all, decodes every message with protobufjs
// against the advertised FileDescriptorSet, checks that joint values change and the URDF
// parameter is served; with --slow-client a second client subscribes to everything and then
// never reads, and the first must keep receiving at full rate. With --no-robot (a camera
// alone) the joint and URDF checks are left out; a video channel's frames must be h264 with
// data and capture timestamps that increase.
// Usage: node foxglove_check.mjs --url ws://127.0.0.1:PORT --robot arm1
//          [--topics joint_state,tf,robot_status] [--seconds 20] [--slow-client] [--no-robot]
// Prints one JSON summary line on stdout; exit 0 = pass, 1 = fail (reasons on stderr).
import { createRequire } from "node:module";
import WebSocket from "ws";

const require = createRequire(import.meta.url);
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const protobuf = require("protobufjs");
require("protobufjs/ext/descriptor");

function parseArgs(argv) {
  const args = { url: "", robot: "arm1", topics: "joint_state,tf", seconds: 20, slowClient: false,
                 noRobot: false };
  for (let i = 0; i < argv.length; i++) {
    const flag = argv[i];
    if (flag === "--url") args.url = argv[++i];
    else if (flag === "--robot") args.robot = argv[++i];
    else if (flag === "--topics") args.topics = argv[++i];
    else if (flag === "--seconds") args.seconds = Number(argv[++i]);
    else if (flag === "--slow-client") args.slowClient = true;
    else if (flag === "--no-robot") args.noRobot = true;
    else throw new Error(`unknown argument ${flag}`);
  }
  if (!args.url) throw new Error("--url ws://HOST:PORT is required");
  return args;
}

// The protobuf type of a channel, from its base64 FileDescriptorSet.
function decoderFor(channel) {
  const bytes = Buffer.from(channel.schema, "base64");
  const set = protobuf.descriptor.FileDescriptorSet.decode(bytes);
  return protobuf.Root.fromDescriptor(set).lookupType(channel.schemaName);
}

function connect(url) {
  const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  return { ws, client: new FoxgloveClient({ ws }) };
}

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));

async function waitFor(condition, timeoutMs) {
  const deadline = Date.now() + timeoutMs;
  while (!condition()) {
    if (Date.now() > deadline) return false;
    await sleep(20);
  }
  return true;
}

// The fast client: subscribes to every channel and decodes everything.
class Watcher {
  constructor(url) {
    const { ws, client } = connect(url);
    this.ws = ws;
    this.client = client;
    this.channels = new Map();       // channel id -> {topic, type}
    this.subscriptions = new Map();  // subscription id -> the same
    this.counts = new Map();    // topic -> decoded messages
    this.errors = [];
    this.jointMin = [];
    this.jointMax = [];
    this.transformsSeen = 0;
    this.videoFrames = 0;       // h264 frames with data and increasing timestamps
    this.lastVideoNs = -1;
    this.parameters = new Map();
    this.serverInfo = null;
    this.closed = false;
    client.on("serverInfo", (info) => (this.serverInfo = info));
    client.on("advertise", (channels) => this.onAdvertise(channels));
    client.on("message", (event) => this.onMessage(event));
    client.on("parameterValues", (event) => {
      for (const p of event.parameters) this.parameters.set(p.name, p.value);
    });
    client.on("status", (s) => s.level >= 2 && this.errors.push(`server status: ${s.message}`));
    client.on("error", (e) => this.errors.push(`client error: ${e?.message ?? e}`));
    client.on("close", () => (this.closed = true));
  }

  onAdvertise(channels) {
    for (const channel of channels) {
      try {
        const entry = { topic: channel.topic, type: decoderFor(channel) };
        this.channels.set(channel.id, entry);
        this.subscriptions.set(this.client.subscribe(channel.id), entry);
      } catch (e) {
        this.errors.push(`schema of ${channel.topic} (${channel.schemaName}): ${e.message}`);
      }
    }
  }

  onMessage(event) {
    const channel = this.subscriptions.get(event.subscriptionId);
    if (!channel) return;
    try {
      const bytes = new Uint8Array(event.data.buffer, event.data.byteOffset, event.data.byteLength);
      const message = channel.type.toObject(channel.type.decode(bytes), { longs: Number });
      this.counts.set(channel.topic, (this.counts.get(channel.topic) ?? 0) + 1);
      this.inspect(channel.topic, message);
    } catch (e) {
      this.errors.push(`decoding ${channel.topic}: ${e.message}`);
    }
  }

  inspect(topic, message) {
    if (topic.endsWith("/joint_state")) {
      (message.joints ?? []).forEach((joint, i) => {
        const value = joint.position_rad ?? joint.positionRad ?? 0;
        this.jointMin[i] = Math.min(this.jointMin[i] ?? value, value);
        this.jointMax[i] = Math.max(this.jointMax[i] ?? value, value);
      });
    } else if (topic.endsWith("/tf")) {
      this.transformsSeen = Math.max(this.transformsSeen, (message.transforms ?? []).length);
    } else if (topic.endsWith("/video")) {
      this.inspectVideo(message);
    }
  }

  inspectVideo(message) {
    const t = message.timestamp ?? {};
    const ns = (t.seconds ?? 0) * 1e9 + (t.nanos ?? 0);
    if (message.format !== "h264") this.errors.push(`video format ${message.format}, not h264`);
    else if (!message.data || message.data.length === 0) this.errors.push("video frame without data");
    else if (ns <= this.lastVideoNs) this.errors.push("video timestamps did not increase");
    else this.videoFrames++;
    this.lastVideoNs = ns;
  }

  total() {
    let sum = 0;
    for (const n of this.counts.values()) sum += n;
    return sum;
  }

  jointRangeRad() {
    return this.jointMax.map((max, i) => max - this.jointMin[i]);
  }
}

// A client that subscribes to everything, then stops reading its socket.
async function startSlowClient(url, channelCount) {
  const { ws, client } = connect(url);
  let subscribed = 0;
  client.on("advertise", (channels) => {
    for (const c of channels) client.subscribe(c.id), subscribed++;
  });
  const ready = await waitFor(() => subscribed >= channelCount, 5000);
  ws._socket.pause();  // never reads again: the server's queue for it fills up
  return { ws, ready, subscribed };
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const expected = args.topics.split(",").map((suffix) => `/${args.robot}/${suffix}`);
  const watcher = new Watcher(args.url);
  const failures = [];
  const topicsSeen = () => [...watcher.channels.values()].map((c) => c.topic);
  const allAdvertised = await waitFor(
    () => expected.every((t) => topicsSeen().includes(t)), args.seconds * 1000);
  if (!allAdvertised) failures.push(`channels missing: ${expected.filter((t) => !topicsSeen().includes(t))}`);
  watcher.client.getParameters([`/${args.robot}/robot_description`], "urdf");

  let slow = null;
  let fastDuringSlow = 0;
  if (args.slowClient) {
    slow = await startSlowClient(args.url, watcher.channels.size);
    if (!slow.ready) failures.push("slow client did not get the channels to subscribe to");
    const before = watcher.total();
    await sleep(3000);
    fastDuringSlow = watcher.total() - before;
  }
  await waitFor(() => expected.every((t) => (watcher.counts.get(t) ?? 0) >= 3) &&
                      (args.noRobot || watcher.jointRangeRad().some((r) => r > 0.01)),
                args.seconds * 1000);

  for (const topic of expected) {
    if (!((watcher.counts.get(topic) ?? 0) > 0)) failures.push(`no decoded message on ${topic}`);
  }
  const range = watcher.jointRangeRad();
  if (!args.noRobot && !range.some((r) => r > 0.01)) {
    failures.push(`joint values did not change: ranges ${range}`);
  }
  if (expected.some((t) => t.endsWith("/video")) && watcher.videoFrames < 3) {
    failures.push(`only ${watcher.videoFrames} good video frames`);
  }
  if (expected.some((t) => t.endsWith("/tf")) && watcher.transformsSeen < 5) {
    failures.push(`tf carried ${watcher.transformsSeen} transforms, expected 5`);
  }
  const urdf = watcher.parameters.get(`/${args.robot}/robot_description`) ?? "";
  if (!args.noRobot && !urdf.includes(`<robot name="${args.robot}">`)) {
    failures.push("robot_description parameter missing");
  }
  if (!watcher.serverInfo?.capabilities?.includes("parameters")) failures.push("serverInfo lacks parameters");
  if (args.slowClient && fastDuringSlow < 20) {
    failures.push(`fast client got only ${fastDuringSlow} messages in 3 s next to the slow client`);
  }
  if (watcher.closed) failures.push("the server closed the fast client");
  failures.push(...watcher.errors);

  const summary = {
    ok: failures.length === 0,
    channels: topicsSeen().length,
    topics: Object.fromEntries(watcher.counts),
    joint_range_rad: range,
    video_frames: watcher.videoFrames,
    fast_messages_during_slow_3s: fastDuringSlow,
    slow_client_subscriptions: slow?.subscribed ?? 0,
    failures,
  };
  console.log(JSON.stringify(summary));
  for (const f of failures) console.error(`foxglove_check: ${f}`);
  watcher.client.close();
  slow?.ws.terminate();
  process.exit(failures.length === 0 ? 0 : 1);
}

main().catch((e) => {
  console.error(`foxglove_check: ${e.stack ?? e}`);
  process.exit(1);
});
