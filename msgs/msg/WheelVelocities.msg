# A controller's command to one foot-bot's differential drive.

# stamp: the stamp of the FootBotSensors message this command answers.
std_msgs/Header header

# The trial of the FootBotSensors message this command answers.
uint64 trial

# Left wheel speed, m/s.
float64 left
# Right wheel speed, m/s.
float64 right
