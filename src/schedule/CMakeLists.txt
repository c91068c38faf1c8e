# schedule: frames of a clip across cores (TBB pipeline), resume, Ctrl-C, progress.
yuz_add_module(schedule
  SOURCES frame_range.cpp interrupt.cpp progress.cpp frame_scheduler.cpp slurm_plan.cpp
          clip.cpp clip_frames.cpp
  DEPS yuz::core yuz::scene yuz::face yuz::render yuz::image TBB::tbb fmt::fmt)
