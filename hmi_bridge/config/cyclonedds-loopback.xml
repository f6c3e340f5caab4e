<?xml version="1.0" encoding="UTF-8"?>
<!--
  liftsim's default Cyclone DDS configuration: all DDS traffic stays on the loopback interface.
  Unicast only (no multicast discovery or data); participants find each other through the
  unicast peer 127.0.0.1, which Cyclone probes on the ports of participant indices 0..20.

  hmi_bridge embeds this file and uses it unless the caller names another configuration file
  (docs/dds.md). Other Cyclone DDS programs (ddsperf, tools, visual clients) can use it with
  CYCLONEDDS_URI=file:///path/to/cyclonedds-loopback.xml.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="false"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>
      <Peers>
        <Peer Address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
