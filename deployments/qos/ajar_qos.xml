<?xml version="1.0" encoding="UTF-8"?>
<!--
  ajar's Fast DDS QoS profiles. Components name a profile per topic (their defaults, or the
  deployment's `topics { name: ... qos_profile: ... }`); QoS is never set in code.
  Every profile exists as <data_writer> and <data_reader> of the same name.

  sensor        best effort, keep last 5, deadline 200 ms: 30-100 Hz sensor streams
  sensor_network  sensor, but reliable (heartbeat every 50 ms): a sensor stream that crosses
                hosts in lockstep (hw/gripper/state to the arm on another host). The lockstep
                world waits until every reader has taken every sample; a best-effort sample lost
                on the network (a cut, a full socket buffer) is never sent again and stalls the
                world for good (seen: network_cut_test, 2026-12-24), a reliable one is repaired.
  sensor_1khz   best effort, keep last 20, deadline 50 ms: 1 kHz F/T
  sensor_1khz_owned  sensor_1khz with EXCLUSIVE ownership: the F/T driver's outputs (ft/wrench,
                ft/wrench_world, ft/status). Of several drivers writing them (a primary and its
                standby, README "Swapping components and standby drivers") a reader takes only
                the strongest alive writer's samples; the strength is the deployment's
                `ownership_strength` of the component (set by the runtime, not here). Every reader
                of these topics must use this profile too: DDS matches no EXCLUSIVE writer with a
                SHARED reader. The 50 ms deadline is also the failover: a reader whose owner
                missed it takes the next strongest writer's samples.
  sensor_owned, state_owned, camera_frame_owned  sensor, state and camera_frame with EXCLUSIVE
                ownership, for a standby of the tactile driver (tactile/frame, tactile/features:
                sensor_owned), of the camera (camera/frame: camera_frame_owned, camera/scan:
                sensor_owned, camera/points: state_owned) or of the arm's outputs to the planner
                side (arm/gripper_pose, arm/joint_states: state_owned). Not these drivers' defaults
                (their readers, the planner's among them, default to the shared profiles): a
                deployment that runs a standby binds them on both drivers and on every reader of
                those topics (README "Swapping components and standby drivers"); a reader left
                SHARED never matches, and in lockstep the world then waits for that pair for good.
  control       reliable, keep last 1, deadline 100 ms: 1 kHz arm state and torque commands
                (reliable: in lockstep a lost sample would stall the world)
  command       reliable, keep last 1, deadline 500 ms, automatic liveliness lease 1 s: planner
                to arm commands; the arm holds when the deadline or the liveliness is missed
  state         reliable, transient local, keep last 1: latest-value topics (observation, status,
                joint states, gripper pose) a late joiner must see
  event         reliable, transient local, keep last 100: semantic events, task goals
  camera_frame  best effort, keep last 2, data sharing on, preallocated memory: 1.5-2 MB plain
                frames travel between processes without a copy
  camera_frame_network  camera_frame for a frame that crosses hosts (deployments/multi_host.pbtxt):
                reliable, heartbeat every 50 ms. A 1.5 MB frame is some 25 UDP datagrams; a
                burst larger than the receiver's socket buffer loses one, and a best-effort
                frame lost in lockstep stalls the world (it waits until every frame is taken).
                Data sharing stays on among the components of one host.
  clock         reliable, keep last 1, volatile: sim time
  trigger       reliable, keep last 10, volatile: requests such as ft/tare
  control_fast  the lockstep pair hw/arm/state + hw/arm/torque_cmd (sim and arm defaults): the
                writer is reliable (so every "control" reader still matches), the reader best
                effort with data sharing on the same host: no acknowledgement traffic and no
                transport copy per 1 ms step. The world re-sends an unanswered state. The
                writer keeps "control"'s 100 ms deadline (a "control" reader requests it); the
                reader requests none (a deadline timer restarted every 1 ms costs a wake-up).
  clock_fast    sim time for readers that need speed more than every single step: writer
                reliable (matches "clock" readers), reader best effort; the world re-sends the
                clock of a step it is waiting on, so a reader never ends behind.
  lockstep      sim/lockstep progress reports (every component to the world): reliable,
                transient local (a world that starts later still gets each component's last
                report), keep last 1 (only the latest matters), data sharing on the same host.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <!-- 4 MiB socket buffers (the kernel caps them at net.core.rmem_max / wmem_max): a 1.5 MB
             camera frame is some 25 datagrams of 64 KiB, and with the default 208 KiB a reader
             that is a moment late drops most of them (perception on another host dropped
             6822 datagrams in 75 s, deployments/multi_host.pbtxt in network namespaces,
             2026-12-17); every drop is a repair round of the reliable frame. -->
        <transport_id>udp</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="ajar_participant">
      <!-- Every ajar participant's (components/runtime Participant takes it when none is named):
           UDPv4 only, no shared-memory transport. Fast DDS 2.9.1's SHM transport crashes a live
           participant at deletion (SharedMemTransport::delete_input_channel, SIGSEGV) when another
           participant on the domain was killed (SIGKILL) before: 3 of 12 runs of
           ft_sensor_driver_test's domain reuse case here (FACTS.md). Same-host samples still go
           zero-copy where a profile below turns data sharing on; it needs no SHM transport. -->
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>udp</transport_id></userTransports>
      </rtps>
    </participant>
    <participant profile_name="ajar_udp_only">
      <!-- For deployments (or tests) whose hosts share /dev/shm but must talk over the network. -->
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>udp</transport_id></userTransports>
      </rtps>
    </participant>

    <data_writer profile_name="sensor">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>BEST_EFFORT</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>200000000</nanosec></period></deadline></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>5</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="sensor">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>BEST_EFFORT</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>200000000</nanosec></period></deadline></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>5</depth></historyQos></topic>
    </data_reader>

    <data_writer profile_name="sensor_owned">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>BEST_EFFORT</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>200000000</nanosec></period></deadline>
        <ownership><kind>EXCLUSIVE</kind></ownership></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>5</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="sensor_owned">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>BEST_EFFORT</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>200000000</nanosec></period></deadline>
        <ownership><kind>EXCLUSIVE</kind></ownership></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>5</depth></historyQos></topic>
    </data_reader>

    <data_writer profile_name="sensor_network">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>200000000</nanosec></period></deadline></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>5</depth></historyQos></topic>
      <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod></times>
    </data_writer>
    <data_reader profile_name="sensor_network">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>200000000</nanosec></period></deadline></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>5</depth></historyQos></topic>
    </data_reader>

    <data_writer profile_name="sensor_1khz">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>BEST_EFFORT</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>50000000</nanosec></period></deadline></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>20</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="sensor_1khz">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>BEST_EFFORT</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>50000000</nanosec></period></deadline></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>20</depth></historyQos></topic>
    </data_reader>

    <data_writer profile_name="sensor_1khz_owned">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>BEST_EFFORT</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>50000000</nanosec></period></deadline>
        <ownership><kind>EXCLUSIVE</kind></ownership></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>20</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="sensor_1khz_owned">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>BEST_EFFORT</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>50000000</nanosec></period></deadline>
        <ownership><kind>EXCLUSIVE</kind></ownership></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>20</depth></historyQos></topic>
    </data_reader>

    <data_writer profile_name="control">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>100000000</nanosec></period></deadline></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="control">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>100000000</nanosec></period></deadline></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_reader>

    <data_writer profile_name="command">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>500000000</nanosec></period></deadline>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>250000000</nanosec></announcement_period></liveliness></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="command">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>500000000</nanosec></period></deadline>
        <liveliness><kind>AUTOMATIC</kind><lease_duration><sec>1</sec><nanosec>0</nanosec></lease_duration></liveliness></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_reader>

    <data_writer profile_name="state">
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="state">
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_reader>

    <data_writer profile_name="state_owned">
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability>
        <ownership><kind>EXCLUSIVE</kind></ownership></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="state_owned">
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability>
        <ownership><kind>EXCLUSIVE</kind></ownership></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_reader>

    <data_writer profile_name="event">
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="event">
      <qos><reliability><kind>RELIABLE</kind></reliability><durability><kind>TRANSIENT_LOCAL</kind></durability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>100</depth></historyQos></topic>
    </data_reader>

    <data_writer profile_name="camera_frame">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>BEST_EFFORT</kind></reliability>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="camera_frame">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>BEST_EFFORT</kind></reliability>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_reader>

    <data_writer profile_name="camera_frame_owned">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>BEST_EFFORT</kind></reliability>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
        <ownership><kind>EXCLUSIVE</kind></ownership></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="camera_frame_owned">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>BEST_EFFORT</kind></reliability>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing>
        <ownership><kind>EXCLUSIVE</kind></ownership></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_reader>

    <data_writer profile_name="camera_frame_network">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>RELIABLE</kind></reliability>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos></topic>
      <times><heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod></times>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="camera_frame_network">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>RELIABLE</kind></reliability>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_reader>

    <data_writer profile_name="clock">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="clock">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_reader>

    <data_writer profile_name="trigger">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="trigger">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos></topic>
    </data_reader>
    <data_writer profile_name="control_fast">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>RELIABLE</kind></reliability>
        <deadline><period><sec>0</sec><nanosec>100000000</nanosec></period></deadline>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="control_fast">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>BEST_EFFORT</kind></reliability>
        <data_sharing><kind>AUTOMATIC</kind></data_sharing></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED</historyMemoryPolicy>
    </data_reader>

    <data_writer profile_name="clock_fast">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>RELIABLE</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_writer>
    <data_reader profile_name="clock_fast">
      <qos><durability><kind>VOLATILE</kind></durability><reliability><kind>BEST_EFFORT</kind></reliability></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
    </data_reader>

    <data_writer profile_name="lockstep">
      <qos><durability><kind>TRANSIENT_LOCAL</kind></durability><reliability><kind>RELIABLE</kind></reliability>
        <data_sharing><kind>OFF</kind></data_sharing></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos></topic>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="lockstep">
      <qos><durability><kind>TRANSIENT_LOCAL</kind></durability><reliability><kind>RELIABLE</kind></reliability>
        <data_sharing><kind>OFF</kind></data_sharing></qos>
      <topic><historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos></topic>
    </data_reader>
  </profiles>
</dds>
