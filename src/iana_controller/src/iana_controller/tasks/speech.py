"""Tasks that only speak: greetings and goodbyes."""
from iana_controller.ports import SayGoal
from iana_controller.tasks.base import ActionStep, IanaTask


class _SayTask(IanaTask):
    """Says one text; an interrupted sentence is cut off and said again from the start on resume."""

    def __init__(self, description, text, language, say_port, server_timeout, person_id, follow_ups=None):
        super().__init__(description)
        self.text = text
        self.language = language
        self.person_id = person_id
        self._step = ActionStep(say_port, "say", server_timeout)
        self._follow_ups = follow_ups or (lambda: [])

    def on_start(self, now):
        self._step.begin(SayGoal(self.text, self.language), now)

    on_resume = on_start

    def on_update(self, now):
        outcome = self._step.poll(now)
        if outcome is not None:
            self.terminate(outcome.succeeded, outcome.reason)

    def on_interrupt(self, now):
        self._step.cancel()

    def on_shutdown(self, now):
        self._step.cancel()

    def follow_ups(self):
        return self._follow_ups()


class GreetKnownTask(_SayTask):
    type_name = "GreetKnown"

    def __init__(self, person_id, name, phrases, say_port, server_timeout):
        super().__init__("greet %s" % name, phrases.say("greet_known", name=name), phrases.language,
                         say_port, server_timeout, person_id)


class GoodbyeKnownTask(_SayTask):
    type_name = "GoodbyeKnown"

    def __init__(self, person_id, name, phrases, say_port, server_timeout):
        super().__init__("say goodbye to %s" % name, phrases.say("goodbye_known", name=name), phrases.language,
                         say_port, server_timeout, person_id)


class GreetUnknownTask(_SayTask):
    """Greets an unknown person; when the greeting is done, getting to know them follows."""

    type_name = "GreetUnknown"

    def __init__(self, person_id, phrases, say_port, server_timeout, then=None):
        """then(): the follow-up tasks (GetToKnow); a failed greeting still leads to the
        name dialog, which does not need the speaker. A cancelled greeting (person left) does not."""
        super().__init__("greet unknown person %d" % person_id, phrases.say("greet_unknown"), phrases.language,
                         say_port, server_timeout, person_id, then)
        self.early_name = None  # a name typed before the question, handed on to GetToKnow


class GoodbyeUnknownTask(_SayTask):
    type_name = "GoodbyeUnknown"

    def __init__(self, person_id, phrases, say_port, server_timeout):
        super().__init__("say goodbye to unknown person %d" % person_id, phrases.say("goodbye_unknown"),
                         phrases.language, say_port, server_timeout, person_id)
