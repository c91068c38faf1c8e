# Rendering on a Slurm cluster, end to end: starts a real single-node cluster (root only).
add_test(NAME farm.slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:yuz>
          ${CMAKE_CURRENT_SOURCE_DIR}/small.toml ${PROJECT_BINARY_DIR}/test-output/slurm)
set_tests_properties(farm.slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE
  ENVIRONMENT "YUZ_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
