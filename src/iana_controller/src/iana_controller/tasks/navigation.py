"""Tasks that move the robot through the iana/navigation/* actions."""
from iana_controller.ports import ExploreGoal, GoToGoal, SayGoal
from iana_controller.tasks.base import ActionStep, IanaTask
from iana_controller.validation import normalise_label


class _NavigationTask(IanaTask):
    """Sends one goal on start and resume, cancels it on interrupt and shutdown."""

    def __init__(self, description, port, action_name, server_timeout):
        super().__init__(description)
        self._step = ActionStep(port, action_name, server_timeout)

    def goal(self, now):
        """The goal to send now, or None if the task has nothing left to do."""
        raise NotImplementedError

    def _send(self, now):
        goal = self.goal(now)
        if goal is None:
            self.terminate(True)
        else:
            self._step.begin(goal, now)

    def on_start(self, now):
        self._send(now)

    def on_resume(self, now):
        self._send(now)

    def on_update(self, now):
        outcome = self._step.poll(now)
        if outcome is not None:
            self.terminate(outcome.succeeded, outcome.reason)

    def on_interrupt(self, now):
        self._step.cancel()

    def on_shutdown(self, now):
        self._step.cancel()


class ExploreTask(_NavigationTask):
    """Explore(until): until [s] absolute ROS time, 0 = until no frontier is left."""

    type_name = "Explore"
    _action = "explore"

    def __init__(self, until, now, port, server_timeout):
        if until:
            description = "%s for %.0f s" % (self._verb(), until - now)
        else:
            description = "%s %s" % (self._verb(), self._open_end())
        super().__init__(description, port, self._action, server_timeout)
        self.until = until

    @staticmethod
    def _verb():
        return "explore"

    @staticmethod
    def _open_end():
        return "until the map is complete"

    def goal(self, now):
        # The deadline is absolute, so a resumed exploration gets only the time that is left.
        if not self.until:
            return ExploreGoal(0.0)
        left = self.until - now
        return ExploreGoal(left) if left > 0.0 else None


class ExploreRandomTask(ExploreTask):
    type_name = "ExploreRandom"
    _action = "explore_random"

    @staticmethod
    def _verb():
        return "drive around randomly"

    @staticmethod
    def _open_end():
        return "until cancelled"


class GoToTask(_NavigationTask):
    type_name = "GoTo"

    def __init__(self, pose, port, server_timeout):
        super().__init__("go to (%.2f, %.2f) in %s" % (pose.x, pose.y, pose.frame_id), port, "go_to", server_timeout)
        self.pose = pose

    def goal(self, now):
        return GoToGoal(self.pose)


class GoToLabelTask(IanaTask):
    """Resolves the label when it starts (the map may have learnt it since the command);
    an unknown label is said aloud and ends the task as failed."""

    type_name = "GoToLabel"

    def __init__(self, label, find_label, go_to_port, say_port, phrases, server_timeout):
        """find_label(normalised text) -> ports.MapLabel or None."""
        super().__init__("go to %s" % label)
        self.label = label
        self._find_label = find_label
        self._nav = ActionStep(go_to_port, "go_to", server_timeout)
        self._say = ActionStep(say_port, "say", server_timeout)
        self._phrases = phrases
        self._target = None
        self._error_text = None

    def on_start(self, now):
        found = self._find_label(normalise_label(self.label))
        if found is None:
            self._error_text = self._phrases.say("unknown_label", label=self.label)
        else:
            self._target = found.approach_pose
        self._send(now)

    def _send(self, now):
        if self._target is not None:
            self._nav.begin(GoToGoal(self._target), now)
        else:
            self._say.begin(SayGoal(self._error_text, self._phrases.language), now)

    def on_resume(self, now):
        self._send(now)

    def on_update(self, now):
        if self._target is not None:
            outcome = self._nav.poll(now)
            if outcome is not None:
                self.terminate(outcome.succeeded, outcome.reason)
        elif self._say.poll(now) is not None:
            # Whether or not speaking worked, the command failed for the same reason.
            self.terminate(False, "unknown label %r" % self.label)

    def on_interrupt(self, now):
        self._nav.cancel()
        self._say.cancel()

    def on_shutdown(self, now):
        self._nav.cancel()
        self._say.cancel()
