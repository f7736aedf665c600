# droplet_sph_node parameters (private names). The scene comes from the launch file's
# `scene` argument (or set ~scene / ~scene_yaml yourself).
publish_rate: 10.0    # Hz, wall clock, (0, 1000]
frame_id: droplet_sph # the cloud's frame: set it as rviz's fixed frame, no TF needed
autostart: true       # start stepping at once; false: wait for control start
exit_at_end: false    # shut the node down when the scene's end time is reached
output_dir: ""        # if set: run.h5, run.xdmf, summary.json there, as droplet_sph_run writes
max_cloud_points: 250000 # the PointCloud2 takes every k-th particle above this many (0: all)
checkpoint_every: 0.0 # if > 0 (sim time) and output_dir is set: output_dir/checkpoint.h5, atomically
