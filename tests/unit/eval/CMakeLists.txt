# ajar_eval_core: judging from sim/truth, summary, shards, merge, world truth (no DDS, no processes).
ajar_add_gtest(eval_core_test SOURCES test_judge.cpp test_campaign.cpp test_pages.cpp LIBS ajar_eval_core ajar_eval_report LABELS unit eval)
