# Run state of the solver.
std_msgs/Header header
string state                # idle | running | paused | finished | failed
float64 sim_time
uint64 step
float64 dt
uint32 particles
float64 steps_per_s
float64 real_time_factor
float64 mass_drift_rel
string last_error
