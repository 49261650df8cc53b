<?xml version="1.0" encoding="UTF-8"?>
<!--
  QoS of the golden-trace driver tests (trace_golden_driver_test.cpp): every input topic of the
  driver under test is bound to "golden", reliable keep-all volatile (outputs: "golden_out"), so the replayed inputs reach the
  driver in full and in order at replay rate 0 (the player then blocks on the driver's
  acknowledgements instead of overwriting samples) and every output reaches the test. The
  deployed drivers use deployments/qos/ajar_qos.xml; only the delivery guarantee differs here.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <data_writer profile_name="golden">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>RELIABLE</kind>
        <max_blocking_time><sec>5</sec><nanosec>0</nanosec></max_blocking_time></reliability></qos>
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>2000</max_samples><max_samples_per_instance>2000</max_samples_per_instance>
          <allocated_samples>100</allocated_samples></resourceLimitsQos></topic>
      <times><heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="golden">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>5000</max_samples><max_samples_per_instance>5000</max_samples_per_instance>
          <allocated_samples>100</allocated_samples></resourceLimitsQos></topic>
    </data_reader>
    <!-- Outputs: also transient local, so samples the driver wrote before its writer discovered the
         test's reader (discovery is not symmetric in time) still reach the test. -->
    <data_writer profile_name="golden_out">
      <qos><durability><kind>TRANSIENT_LOCAL</kind></durability><reliability><kind>RELIABLE</kind>
        <max_blocking_time><sec>5</sec><nanosec>0</nanosec></max_blocking_time></reliability></qos>
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>5000</max_samples><max_samples_per_instance>5000</max_samples_per_instance>
          <allocated_samples>100</allocated_samples></resourceLimitsQos></topic>
      <times><heartbeatPeriod><sec>0</sec><nanosec>5000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="golden_out">
      <qos><durability><kind>TRANSIENT_LOCAL</kind></durability><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos><max_samples>10000</max_samples><max_samples_per_instance>10000</max_samples_per_instance>
          <allocated_samples>100</allocated_samples></resourceLimitsQos></topic>
    </data_reader>
  </profiles>
</dds>
