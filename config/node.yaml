# droplet_sph_node parameters (private names; docs/ros_api.md lists them all). The scene
# comes from the launch file's `scene` argument (or set ~scene / ~scene_yaml yourself).
# ~frame_id defaults to <namespace>/droplet_sph (droplet_sph at the root).
publish_rate: 10.0    # Hz, wall clock, (0, 1000]
autostart: true       # start stepping at once; false: wait for control start
exit_at_end: false    # shut the node down when the scene's end time is reached
output_dir: ""        # if set: run.h5, run.xdmf, summary.json there, as droplet_sph_run writes
max_cloud_points: 250000 # the PointCloud2 takes every k-th particle above this many (0: all)
checkpoint_every: 0.0 # if > 0 (sim time) and output_dir is set: output_dir/checkpoint.h5, atomically
publish_clock: true   # rosgraph_msgs/Clock on /clock (the run's sim time), from the first step
clock_rate: 50.0      # Hz of wall clock, (0, 1000]
threads: 0            # OpenMP threads of the solver (0: OpenMP's default, OMP_NUM_THREADS or every core)
