<?xml version="1.0" encoding="UTF-8"?>
<!--
  Opt-in multi-host profile for snake_dc (the default keeps DDS on 127.0.0.1, see
  components/runtime/include/snake_dc/runtime/dds_participant.hpp). Use on a robot network:
    export SNAKE_DC_DDS_PROFILES_FILE=/path/to/multi_host.xml
    export SNAKE_DC_DDS_PROFILE=snake_dc_multi_host
  Discovery by unicast initial peers (list every host below, replacing the example addresses).
  Status: loads in Fast DDS 2.9; a two-namespace test on one machine did not discover (Fast DDS
  treats both namespaces as the same host and uses loopback between them) and is left open.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>snake_udp</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>16</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="snake_dc_multi_host">
      <rtps>
        <userTransports>
          <transport_id>snake_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <initialPeersList>
            <locator><udpv4><address>10.200.0.1</address></udpv4></locator>
            <locator><udpv4><address>10.200.0.2</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
