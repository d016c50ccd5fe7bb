# One task of the controller's task system (thesis §3.5).
uint8 PENDING     = 0
uint8 RUNNING     = 1
uint8 INTERRUPTED = 2
uint8 SHUTDOWN    = 3

uint32 id                      # unique while the controller runs
string type                    # task class, e.g. "Explore", "GoTo", "GreetKnown"
string description             # human-readable, e.g. "go to room 5.2C"
uint8 state                    # PENDING, RUNNING, INTERRUPTED or SHUTDOWN
time created                   # when the task was queued
