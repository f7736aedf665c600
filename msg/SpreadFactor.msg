# Spread of the drop along the wall.
std_msgs/Header header
float64 sim_time            # simulation time [s]
float64 spread_factor       # contact-line diameter over initial drop diameter D/D0
float64 contact_line_speed  # d(spread radius)/dt [m/s], positive when advancing
