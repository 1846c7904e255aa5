<?xml version="1.0" encoding="UTF-8"?>
<!--
  Opt-in multi-host profile for snake_dc (the default keeps DDS on 127.0.0.1, see
  runtime/include/snake_dc/runtime/dds_participant.hpp). Use on a robot network:
    export SNAKE_DC_DDS_PROFILES_FILE=/path/to/multi_host.xml
    export SNAKE_DC_DDS_PROFILE=snake_dc_multi_host
  Discovery by unicast initial peers (list every host below, replacing the example addresses),
  UDPv4 only (shared memory is per machine). Tested between two network namespaces joined by a
  veth pair with exactly these addresses (tests/dds/test_multi_host.cpp): the simulator's feedback
  crosses with this profile and does not with the default loopback one.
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
