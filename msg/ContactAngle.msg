# Measured and applied contact angles of the drop (degrees, measured inside the liquid).
std_msgs/Header header
float64 sim_time            # simulation time [s]
float64 fit_deg             # circle fit to the interface away from the wall band
float64 left_local_deg      # the interface's angle at the left contact line (NaN if none)
float64 right_local_deg     # the interface's angle at the right contact line (NaN if none)
float64 theta_d_deg         # theta_D the wetting model applied this step (hysteresis: mean of the lines)
float64 theta_a_deg         # hysteresis laws: the advancing angle this step (Kistler-moved), else NaN
float64 theta_r_deg         # hysteresis laws: the receding angle this step (Kistler-moved), else NaN
