<?xml version="1.0" encoding="UTF-8"?>
<!-- handpick Cyclone DDS profile: every process on this one machine (tests, demos, CI).
     Loopback only, unicast discovery to 127.0.0.1: nothing leaves the machine, and it works
     where lo has no multicast. Give each test run its own - -domain so parallel runs on one
     machine never see each other. HANDPICK_DDS_TAG (optional) sets a domain tag: only
     participants with the same tag discover each other, so concurrent test runs can also
     share a domain id without interfering. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <Tag>${HANDPICK_DDS_TAG:-}</Tag>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>40</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
