# One foot-bot's sensor readings at one control tick, all normalised to [0, 1].
# float64 on purpose: the in-process episode computes in f64 and the DDS path
# must give bit-identical trajectories.

# stamp: simulation time of the tick the readings belong to; frame_id: the robot's base_link.
std_msgs/Header header

# The trial the readings belong to: the simulator's trial id (by default the episode
# seed). A controller answers with it; the simulator acts only on commands of its own.
uint64 trial

# Light ring: sensor i at 7.5 + 15 * i degrees counter-clockwise from the front.
float64[24] light
# Proximity ring, same angles as the light ring.
float64[24] proximity
# Motor ground sensors: front-left, back-left, back-right, front-right.
float64[4] ground
# LiDAR sectors: sector k looks at 45 * k degrees (0 ahead, 2 to the left).
float64[8] lidar
