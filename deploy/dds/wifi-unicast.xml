<?xml version="1.0" encoding="UTF-8"?>
<!-- handpick Cyclone DDS profile: Wi-Fi (or any network where multicast is unreliable or
     blocked). No multicast at all; discovery by unicast to an explicit list of peers.
     Peers, either or both:
       - environment: HANDPICK_DDS_PEER=<address of the other machine> (one address; the
         default "localhost" keeps the profile loadable when it is unset);
       - command line: every handpick program takes - -dds-peer ADDR, repeatable, which adds
         peers to this profile (e.g. the station lists the robot, the robot lists the station
         and the monitoring laptop).
     Each side must list the other: discovery goes both ways.
     Samples are small; MaxMessageSize below the Wi-Fi MTU avoids IP fragmentation, where one
     lost fragment would lose a whole datagram. The exception, camera frames (up to 512 KiB,
     typically 5-60 KB at 640x480), go as DDS fragments of this size: best-effort, so a frame
     with a lost fragment is dropped whole (the recording skips to the next key frame); the
     live view goes over WebRTC instead. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface autodetermine="true"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <MaxMessageSize>1400B</MaxMessageSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="${HANDPICK_DDS_PEER:-localhost}"/>
      </Peers>
    </Discovery>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
