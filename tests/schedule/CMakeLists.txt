yuz_add_test(schedule SOURCES frame_range_test.cpp frame_scheduler_test.cpp slurm_plan_test.cpp DEPS yuz::schedule)
