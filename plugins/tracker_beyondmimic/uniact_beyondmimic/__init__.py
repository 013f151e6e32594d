"""UniAct trackers for the G1 in MuJoCo (BeyondMimic-style policies, PD baseline).

Trackers are registered only once they can run with what this distribution installs.
"""
