"""Which door-sign viewpoints are listed and which have had their ReadSign (no ROS).

Viewpoints come from text recognition as a full list each time. Positions within `radius` of
each other are the same viewpoint: a re-estimated sign moves its viewpoint by a few cm, and
must not cause a second detour. A viewpoint that had its ReadSign and then left the list was
dealt with by text recognition; if it comes back, text recognition asks for it again (a sign
read once is no label yet), and it gets another ReadSign, up to `max_reads` in all, so a list
that flickers cannot keep the robot driving back.
"""
import math


class _Claim:
    def __init__(self, pose):
        self.pose = pose
        self.reads = 1
        self.active = True  # listed without a break since its last ReadSign


class SignViewpoints:
    def __init__(self, radius=0.5, max_reads=3):
        """radius [m]: viewpoints closer than this are one; max_reads: ReadSigns per viewpoint."""
        self.radius = float(radius)
        self.max_reads = int(max_reads)
        self._listed = []   # ports.Pose, the latest list
        self._claims = []   # _Claim, one per viewpoint that got (or has) its ReadSign

    def _near(self, pose, poses):
        return any(math.hypot(pose.x - p.x, pose.y - p.y) < self.radius for p in poses)

    def _claim_of(self, pose):
        for claim in self._claims:
            if math.hypot(pose.x - claim.pose.x, pose.y - claim.pose.y) < self.radius:
                return claim
        return None

    def update(self, poses):
        listed = list(poses)
        for claim in self._claims:
            if not self._near(claim.pose, listed):
                claim.active = False
        self._listed = listed  # replaced whole: readers on other threads see old or new

    def is_listed(self, pose):
        return self._near(pose, self._listed)

    def next_unclaimed(self):
        """The first listed viewpoint that may have a ReadSign now, or None."""
        for pose in self._listed:
            claim = self._claim_of(pose)
            if claim is None or (not claim.active and claim.reads < self.max_reads):
                return pose
        return None

    def claim(self, pose):
        claim = self._claim_of(pose)
        if claim is None:
            self._claims.append(_Claim(pose))
        else:
            claim.pose, claim.reads, claim.active = pose, claim.reads + 1, True
