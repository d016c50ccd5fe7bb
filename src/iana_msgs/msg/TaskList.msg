# The controller's tasks: the running one first, then interrupted (most recent first), then pending in order.
std_msgs/Header header         # stamp of the change
Task[] tasks
