//! PidController FMU: one PID loop per lumbar level driving the left or right muscle.
