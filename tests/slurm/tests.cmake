# The README's Slurm job array on a real single-node Slurm on localhost (scripts/slurm_local.sh):
# 4 shards through sbatch --array, merged, byte-identical to the single-process sweep.csv.
# Exit 77 (Slurm not installed, not root, a daemon does not start) is a skip; the reason is in
# the test's output (scripts/test.sh prints it). Installed by `scripts/setup.sh --slurm`.
# RUN_SERIAL: it starts daemons and reports a wall time; it does not share ports or folders.
add_test(NAME slurm_local_job_array
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm_local.sh --bin $<TARGET_FILE:hocbf-sim>)
set_tests_properties(slurm_local_job_array PROPERTIES
  LABELS slurm SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 420)

# The job script the README shows is the file slurm_local.sh submits (needs no Slurm).
add_test(NAME slurm_readme_job_script
  COMMAND ${PROJECT_SOURCE_DIR}/tests/slurm/readme_job_script.sh
          ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/scripts/slurm_sweep_array.sh)
set_tests_properties(slurm_readme_job_script PROPERTIES LABELS slurm)
