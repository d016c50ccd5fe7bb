"""Task receiver (thesis §3.5.1, §4.4.2): turns commands and person events into tasks.

Every entry point may be called from any thread. Checks that need no state reject bad
input at once; checks that need the task list run on the task thread (TaskSystem.post).
Each rejection is logged and handed to report_error(command, reason), which the node
publishes for the UI; the controller itself keeps running.
"""
import logging
from dataclasses import dataclass
from typing import Callable, Optional

from iana_controller import validation
from iana_controller.sign_viewpoints import SignViewpoints
from iana_controller.task import TaskState
from iana_controller.tasks import (
    ExploreRandomTask, ExploreTask, GetToKnowTask, GoodbyeKnownTask, GoodbyeUnknownTask, GoToLabelTask,
    GoToTask, GreetKnownTask, GreetUnknownTask, ReadSignTask)

_LOG = logging.getLogger("iana_controller")


@dataclass
class Ports:
    explore: object
    explore_random: object
    go_to: object
    say: object
    person_store: object
    sign_visited: Optional[Callable] = None  # sign_visited(ports.Pose): a ReadSign ended
    # frames_read_since(t) -> int: text-recognition results (texts_in_image) of images taken at or after t [s];
    # None: ReadSign waits its whole dwell time
    frames_read_since: Optional[Callable] = None


@dataclass(frozen=True)
class ControllerConfig:
    server_timeout: float = 5.0   # s an action goal may wait for a connected server
    name_timeout: float = 60.0    # s GetToKnow waits for a typed name
    read_signs_while_exploring: bool = True
    sign_dwell: float = 6.0       # s ReadSign waits at most at a viewpoint for the sign to be read
    sign_radius: float = 0.5      # m viewpoints closer than this are the same one
    sign_max_reads: int = 3       # ReadSigns of one viewpoint that left the list and came back
    sign_frames: int = 0          # ReadSign leaves after this many OCR results from the viewpoint (0: dwell only)


# Tasks a ReadSign may interrupt (interrupt_rules agrees); it is only offered while one runs.
_EXPLORING = (ExploreTask, ExploreRandomTask)


class Controller:
    def __init__(self, system, ports, phrases, config, report_error, log=_LOG):
        self._system = system
        self._ports = ports
        self._phrases = phrases
        self._config = config
        self._report_error = report_error
        self._log = log
        self._labels = {}             # normalised text -> ports.MapLabel; replaced whole
        self._present_known = set()   # person ids (database) currently in view
        self._present_unknown = set()  # tracker ids currently in view
        self._named = {}  # tracker id -> (database id, name) of unknown persons stored while in view
        self._signs = SignViewpoints(config.sign_radius, config.sign_max_reads)

    # ---------------------------------------------------------------- user commands
    def explore(self, until, now):
        return self._explore(ExploreTask, self._ports.explore, "explore", until, now)

    def explore_random(self, until, now):
        return self._explore(ExploreRandomTask, self._ports.explore_random, "explore_random", until, now)

    def _explore(self, cls, port, command, until, now):
        problem = validation.until_problem(until, now)
        if problem:
            return self._reject(command, problem)
        task_id = self._system.submit(cls(until, now, port, self._config.server_timeout), now)
        self._system.post(self._offer_sign_read)  # signs seen before this exploration started
        return task_id

    def go_to(self, pose, now):
        problem = validation.pose_problem(pose)
        if problem:
            return self._reject("go_to", problem)
        task = GoToTask(validation.normalised_pose(pose), self._ports.go_to, self._config.server_timeout)
        return self._system.submit(task, now)

    def go_to_label(self, label, now):
        problem = validation.label_problem(label)
        if problem:
            return self._reject("go_to_label", problem)
        # Looked up when the task starts, in the newest table: the label may be read meanwhile.
        task = GoToLabelTask(label, lambda text: self._labels.get(text), self._ports.go_to, self._ports.say,
                             self._phrases, self._config.server_timeout)
        return self._system.submit(task, now)

    def cancel(self, task_id):
        def handle(now):
            if self._system.find(task_id) is None:
                self._reject("cancel", "no task with id %d" % task_id)
            else:
                self._system.cancel(task_id, "cancelled by the user")
        self._system.post(handle)

    def person_name(self, person_id, name):
        problem = validation.name_problem(name)
        if problem:
            return self._reject("person_name", problem)
        name = name.strip()

        def handle(now):
            waiting = [t for t in self._system.tasks()
                       if isinstance(t, (GetToKnowTask, GreetUnknownTask)) and t.person_id == person_id]
            if not waiting:
                self._reject("person_name", "nobody with person id %d is waiting for a name" % person_id)
                return
            for task in waiting:
                if isinstance(task, GetToKnowTask):
                    task.offer_name(name)
                else:  # the name came before the question: keep it for the GetToKnow that follows
                    task.early_name = name
        self._system.post(handle)
        return True

    # ---------------------------------------------------------------- map labels
    def map_labels(self, labels):
        """labels: iterable of ports.MapLabel; the newest list replaces the old one."""
        table = {}
        for label in labels:
            if validation.label_problem(label.text) is None:
                table[validation.normalise_label(label.text)] = label
            else:
                self._log.warning("ignoring map label %r: %s" % (label.text, validation.label_problem(label.text)))
        self._labels = table  # one reference assignment: readers see the old or the new table

    # ---------------------------------------------------------------- door signs
    def sign_viewpoints(self, poses):
        """poses: ports.Pose list, where to stand to read each unread sign (the newest list)."""
        valid = []
        for pose in poses:
            problem = validation.pose_problem(pose)
            if problem:
                self._log.warning("ignoring sign viewpoint: %s" % problem)
            else:
                valid.append(pose)  # kept as published: it is reported back as visited
        self._signs.update(valid)
        self._system.post(self._offer_sign_read)

    def _offer_sign_read(self, now):
        """Interrupts a running exploration with one ReadSign for the next unvisited viewpoint
        (runs on the task thread; the next one is offered when this one has ended)."""
        if not self._config.read_signs_while_exploring:
            return
        tasks = self._system.tasks()
        running = tasks[0] if tasks and tasks[0].state == TaskState.RUNNING else None
        if not isinstance(running, _EXPLORING) or any(isinstance(t, ReadSignTask) for t in tasks):
            return
        viewpoint = self._signs.next_unclaimed()
        if viewpoint is None:
            return
        self._signs.claim(viewpoint)  # one ReadSign per listing of a viewpoint, however it ends
        self._system.submit(ReadSignTask(viewpoint, self._ports.go_to, self._config.server_timeout,
                                         self._config.sign_dwell,
                                         lambda: self._signs.is_listed(viewpoint), self._sign_visited,
                                         self._ports.frames_read_since, self._config.sign_frames), now)

    def _sign_visited(self, viewpoint):
        if self._ports.sign_visited is None:
            return
        try:
            self._ports.sign_visited(viewpoint)
        except Exception as error:
            self._log.error("could not report the visited sign viewpoint: %r" % (error,))

    # ---------------------------------------------------------------- person events
    def known_person_entered(self, person_id, name, now):
        problem = validation.name_problem(name)
        if problem or person_id == 0:
            return self._reject("known_person_entered", problem or "person id 0 is not a database id")
        name = name.strip()

        def handle(now):
            if person_id in self._present_known:
                self._log.info("known person %d entered again without leaving; not greeting twice" % person_id)
                return
            self._present_known.add(person_id)
            self._system.submit(GreetKnownTask(person_id, name, self._phrases, self._ports.say,
                                               self._config.server_timeout), now)
        self._system.post(handle)
        return True

    def known_person_left(self, person_id, name, now):
        def handle(now):
            if person_id not in self._present_known:
                self._reject("known_person_left", "person %d left but was never seen entering" % person_id)
                return
            self._present_known.discard(person_id)
            if not self._cancel_for_person(GreetKnownTask, person_id):
                self._system.submit(GoodbyeKnownTask(person_id, name.strip() or "?", self._phrases, self._ports.say,
                                                     self._config.server_timeout), now)
        self._system.post(handle)
        return True

    def unknown_person_entered(self, person_id, face_vectors, now):
        if not face_vectors:
            self._log.warning("unknown person %d came without face vectors; greeting only" % person_id)

        def handle(now):
            if person_id in self._present_unknown:
                self._log.info("unknown person %d entered again without leaving; ignored" % person_id)
                return
            self._present_unknown.add(person_id)
            # Without embeddings there is nothing to store, so there is no point in asking the name.
            then = (lambda: [self._get_to_know(person_id, face_vectors, greet)]) if face_vectors else None
            greet = GreetUnknownTask(person_id, self._phrases, self._ports.say, self._config.server_timeout, then)
            self._system.submit(greet, now)
        self._system.post(handle)
        return True

    def _get_to_know(self, person_id, face_vectors, greet):
        task = GetToKnowTask(person_id, face_vectors, self._phrases, self._ports.say, self._ports.person_store,
                             self._config.server_timeout, self._config.name_timeout)
        if greet.early_name is not None:
            task.offer_name(greet.early_name)
        return task

    def unknown_person_left(self, person_id, now):
        def handle(now):
            if person_id not in self._present_unknown:
                self._reject("unknown_person_left", "unknown person %d left but was never seen entering" % person_id)
                return
            self._present_unknown.discard(person_id)
            # Thesis §3.9.2.5: stop asking for the name of someone who is gone.
            asked = self._cancel_for_person(GetToKnowTask, person_id)
            greeted = self._cancel_for_person(GreetUnknownTask, person_id)
            named = self._named.pop(person_id, None)
            if named is not None:  # introduced themself meanwhile: say goodbye by name
                self._system.submit(GoodbyeKnownTask(named[0], named[1], self._phrases, self._ports.say,
                                                     self._config.server_timeout), now)
            elif not greeted:
                self._system.submit(GoodbyeUnknownTask(person_id, self._phrases, self._ports.say,
                                                       self._config.server_timeout), now)
            if asked:
                self._log.info("unknown person %d left before giving a name; nothing stored" % person_id)
        self._system.post(handle)
        return True

    # ---------------------------------------------------------------- helpers
    def _cancel_for_person(self, cls, person_id):
        """Cancel tasks of cls for person_id; True if one was cancelled (runs on the task thread)."""
        found = False
        for task in self._system.tasks():
            if isinstance(task, cls) and task.person_id == person_id:
                self._system.cancel(task.id, "person %d left" % person_id)
                found = True
        return found

    def _reject(self, command, reason):
        self._log.error("rejected %s: %s" % (command, reason))
        try:
            self._report_error(command, reason)
        except Exception as error:
            self._log.error("could not report the rejection: %r" % (error,))
        return None

    def task_finished(self, task):
        """Wire to TaskSystem(on_finished=...) (runs on the task thread): a failed task is an error
        the user should see; a stored person is remembered for a goodbye by name."""
        outcome = task.outcome
        if isinstance(task, GetToKnowTask) and task.stored_person_id is not None \
                and task.person_id in self._present_unknown:
            self._named[task.person_id] = (task.stored_person_id, task.name)
        if not outcome.succeeded and not outcome.cancelled:
            if getattr(task, "reports_failures", True):
                self._report_error(task.type_name, outcome.reason)
            else:
                self._log.warning("%s ended without success: %s" % (task.type_name, outcome.reason))
        # An exploration that resumes now may meet viewpoints that appeared meanwhile.
        self._system.post(self._offer_sign_read)
