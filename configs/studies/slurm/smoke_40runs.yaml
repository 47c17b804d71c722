# Not a study: the 40-run sweep scripts/slurm_local.sh runs as a 4-task Slurm job array and in
# one process, to compare the two sweep.csv byte for byte. The random_bias study's set-up cut to
# 6 s (past the obstacle: the HOCBF runs collide in some seeds, the HO-MR-CBF ones do not), so the
# 40 rows differ from one another and a lost, repeated or misplaced shard shows.
#   scripts/slurm_local.sh --sweep configs/studies/slurm/smoke_40runs.yaml
base: ../../paper/fig2_homrcbf.yaml
set:
  sensing.error: {type: random_bias, magnitude: 1.0}
  simulation.duration: 6.0
  # The MPC's wall-clock cap out of the way: under a loaded machine (four
  # shards at once on two cores) a 1 s cap could bind before the evaluation
  # cap and make a row depend on the load instead of the scenario.
  controller.max_time: 60
grid:
  filter.type: [hocbf, ho-mr-cbf]
seeds: 20
seed: 20240603
