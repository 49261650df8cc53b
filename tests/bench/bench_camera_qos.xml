<?xml version="1.0" encoding="UTF-8"?>
<!--
  Profiles of bench_camera_frame_latency's copying paths, next to the project's zero-copy
  "camera_frame" profile (deployments/qos/ajar_qos.xml, used as is for the loaned path):
    camera_frame_copy   same as camera_frame (best effort, keep last 2, preallocated) but data
                        sharing OFF: every sample is serialised into a transport and copied out
    bench_shm_only      participant with only the shared-memory transport, 16 MB segment (so a
                        1.8 MB frame is not limited by the 512 KiB default)
    bench_udp_only      participant with only UDPv4 (loopback between the two processes)
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>bench_shm</transport_id>
        <type>SHM</type>
        <segment_size>16777216</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>bench_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="bench_shm_only">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>bench_shm</transport_id></userTransports>
      </rtps>
    </participant>
    <participant profile_name="bench_udp_only">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>bench_udp</transport_id></userTransports>
      </rtps>
    </participant>
    <data_writer profile_name="camera_frame_copy">
      <qos><reliability><kind>BEST_EFFORT</kind></reliability>
        <data_sharing><kind>OFF</kind></data_sharing></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="camera_frame_copy">
      <qos><reliability><kind>BEST_EFFORT</kind></reliability>
        <data_sharing><kind>OFF</kind></data_sharing></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_reader>
  </profiles>
</dds>
