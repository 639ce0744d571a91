# Lifecycle event of one task, published by the scheduler for logs, Gantt charts and tests.
uint8 STARTED=0
uint8 SUCCEEDED=1
uint8 FAILED=2
uint8 REASSIGNED=3                   # a task moved between agents (reschedule, reassign, delegate)
uint8 REFUSED=4                      # a HumanCommand was refused; detail says why
uint8 JOB_FINISHED=5                 # the job is done; detail holds the makespan and the run record path
uint8 RESUMED=6                      # the scheduler restarted and resumed the job from its state file; task_id: the
                                     # robot task it asks the execution layer about ("" for none)

uint8 AGENT_HUMAN=0
uint8 AGENT_ROBOT=1

Header header                        # stamp = time of the event (sim time)
string job
string task_id
uint8 agent                          # AGENT_*
uint8 event                          # one of STARTED..RESUMED
uint8 error                          # ExecuteTaskResult error code when event == FAILED (0 otherwise)
string detail                        # human-readable explanation
