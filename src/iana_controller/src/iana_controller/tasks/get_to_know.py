"""GetToKnow (thesis §3.5.1, §3.9.2.5): ask an unknown person's name, store them, thank them.

The UI opens its name dialog on UnknownPersonEntered; this task says the question, waits for
the matching PersonName, stores the person through the person-data service and says thanks.
The controller cancels the task when the person leaves, so nothing is stored for someone who
went away; a name that never comes ends the task after name_timeout.
"""
from iana_controller.ports import SayGoal
from iana_controller.tasks.base import ActionStep, IanaTask

ASKING, WAITING_FOR_NAME, STORING, THANKING = "asking", "waiting for name", "storing", "thanking"


class GetToKnowTask(IanaTask):
    type_name = "GetToKnow"

    def __init__(self, person_id, face_vectors, phrases, say_port, store, server_timeout, name_timeout):
        """name_timeout [s]: running time to wait for the name after asking."""
        super().__init__("get to know unknown person %d" % person_id)
        self.person_id = person_id
        self.stored_person_id = None
        self._face_vectors = face_vectors
        self._phrases = phrases
        self._say = ActionStep(say_port, "say", server_timeout)
        self._store = store
        self._name_timeout = name_timeout
        self._phase = ASKING
        self._name = None
        self._pending_store = None
        self._waited = 0.0         # s of running time spent waiting for the name
        self._waiting_since = None

    @property
    def phase(self):
        return self._phase

    @property
    def name(self):
        """The name offered for this person, None until one arrived."""
        return self._name

    def offer_name(self, name):
        """The validated name the user typed for this person (may arrive in any state)."""
        if self._name is None:
            self._name = name

    def on_start(self, now):
        self._enter(ASKING, now)

    def _enter(self, phase, now):
        self._phase = phase
        if phase == ASKING:
            self._say.begin(SayGoal(self._phrases.say("ask_name"), self._phrases.language), now)
        elif phase == THANKING:
            self._say.begin(SayGoal(self._phrases.say("thank_name", name=self._name), self._phrases.language), now)
        elif phase == WAITING_FOR_NAME:
            self._waiting_since = now
        elif phase == STORING:
            self._pending_store = self._store.add(self._name, self._face_vectors)

    def on_update(self, now):
        if self._phase == ASKING:
            # A failed question does not end the task: the UI dialog asks as well.
            if self._say.poll(now) is not None:
                self._enter(WAITING_FOR_NAME, now)
        if self._phase == WAITING_FOR_NAME:
            if self._name is not None:
                self._enter(STORING, now)
            elif self._waited + (now - self._waiting_since) > self._name_timeout:
                self.terminate(False, "no name for person %d within %.0f s" % (self.person_id, self._name_timeout))
        if self._phase == STORING and self._pending_store.done():
            result = self._pending_store.result()
            if not result.success:
                self.terminate(False, "storing %s failed: %s" % (self._name, result.message))
                return
            self.stored_person_id = result.person_id
            self._enter(THANKING, now)
        if self._phase == THANKING and self._say.poll(now) is not None:
            self.terminate(True)

    def on_interrupt(self, now):
        self._say.cancel()
        if self._phase == WAITING_FOR_NAME:
            self._waited += now - self._waiting_since

    def on_resume(self, now):
        if self._phase == WAITING_FOR_NAME:
            self._waiting_since = now
        elif self._phase in (ASKING, THANKING):
            self._enter(self._phase, now)
        # STORING: the service call kept running; its result is read in the next update.

    def on_shutdown(self, now):
        self._say.cancel()
