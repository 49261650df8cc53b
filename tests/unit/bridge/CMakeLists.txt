# unit tests of the Foxglove bridge (components/bridge): protocol messages, publish policy, views.
ajar_add_gtest(test_bridge_protocol SOURCES protocol_test.cpp LIBS ajar_bridge_protocol LABELS unit bridge)
ajar_add_gtest(test_bridge_views SOURCES views_test.cpp
  LIBS ajar_bridge_views ajar_trace_idl ajar_msgs fastcdr LABELS unit bridge)
