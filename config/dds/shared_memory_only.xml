<?xml version="1.0" encoding="UTF-8" ?>
<!-- Every participant on Fast DDS's shared-memory transport alone: data and discovery never touch
     a network interface, loopback included. For a single-host system of Fast DDS processes only
     (the components, snake_launch, the bridge): tools on UDP (snakectl) and other vendors (Cyclone
     DDS) cannot reach it. Why it exists: with shared memory and UDP both enabled, Fast DDS 2.9.1
     (Debian 12) carries every sample between our processes over UDP loopback (docs/performance.md,
     "Where the loop's time goes"); here it cannot.
       SNAKE_DC_DDS_PROFILES_FILE=config/dds/shared_memory_only.xml SNAKE_DC_DDS_PROFILE=shared_memory_only -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>shm</transport_id>
      <type>SHM</type>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="shared_memory_only">
    <rtps>
      <userTransports>
        <transport_id>shm</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
