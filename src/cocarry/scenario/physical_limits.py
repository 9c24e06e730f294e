"""What a person and the robot can physically do: scenario values beyond these are rejected.

Sources, restated: people walk at 1.2-1.5 m/s by preference and about 2.5 m/s at the fastest
before they run; carrying a table together, far slower (the paper's partners: 0.2-0.5 m/s).
Side-stepping is at most about 1 m/s, turning on the spot about pi rad/s. The robot's speed
is bounded by its walking generator (walking.pattern_generator) when it walks, and by the
same human-scale bounds otherwise.
"""

from __future__ import annotations

#: The partner's largest scripted frontal speed [m/s] (a fast walk, not a run).
PERSON_FRONTAL_M_S = 2.5
#: The partner's largest scripted lateral speed [m/s].
PERSON_LATERAL_M_S = 1.0
#: The partner's largest scripted yaw rate [rad/s].
PERSON_YAW_RATE_RAD_S = 3.2
#: A robot without legs (carried rigidly): the same bounds as a person's.
ROBOT_FRONTAL_M_S = PERSON_FRONTAL_M_S
ROBOT_LATERAL_M_S = PERSON_LATERAL_M_S
ROBOT_YAW_RATE_RAD_S = PERSON_YAW_RATE_RAD_S
