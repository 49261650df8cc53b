# ajar_eval_core: judging from sim/truth, summary, shards, merge, world truth (no DDS, no processes).
ajar_add_gtest(eval_core_test SOURCES judge_test.cpp campaign_test.cpp pages_test.cpp LIBS ajar_eval_core ajar_eval_report LABELS unit eval)
# The offline perception campaign (issue 13): scoring (unit) and 10 rendered worlds (about 5 s).
if(TARGET ajar_eval_perception)
  ajar_add_gtest(eval_perception_test SOURCES perception_campaign_test.cpp LIBS ajar_eval_perception
    LABELS perception unit eval)
endif()
