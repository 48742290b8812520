<?xml version="1.0" encoding="UTF-8"?>
<!-- handpick Cyclone DDS profile: wired LAN with working multicast (the simplest case).
     Discovery by multicast on the interface Cyclone picks (the fastest non-loopback one).
     On a machine with several interfaces, pin one by replacing the NetworkInterface line with
     <NetworkInterface name="eth0"/>.
     Use: operator_station --dds-profile deploy/dds/lan.xml (or HANDPICK_DDS_PROFILE=...). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface autodetermine="true"/>
      </Interfaces>
      <AllowMulticast>default</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
    </Discovery>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
