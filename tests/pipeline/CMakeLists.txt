filosim_add_test_suite(pipeline
  SOURCES test_stage_plan.cpp test_output_folder.cpp
  LIBS filosim::pipeline filosim::scene)
