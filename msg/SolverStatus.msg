# Run state of the solver.
std_msgs/Header header
string state                # idle | running | paused | finished | failed
float64 sim_time
uint64 step
float64 dt
uint32 particles            # fluid + wall particles (~particles adds their mirror images)
uint32 fluid_particles
float64 steps_per_s
float64 real_time_factor    # sim seconds per wall second over the last second
float64 mass_drift_rel
string last_error
