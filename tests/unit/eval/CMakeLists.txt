# ajar_eval_core: judging from sim/truth, summary, shards, merge, world truth (no DDS, no processes).
ajar_add_gtest(eval_core_test SOURCES test_judge.cpp test_campaign.cpp LIBS ajar_eval_core LABELS unit eval)
