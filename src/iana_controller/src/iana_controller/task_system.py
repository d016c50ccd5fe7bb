"""The thesis' task system (§3.5.3): at most one running task, an interrupt stack and a pending queue.

Threading: ``submit``, ``post`` and ``cancel`` may be called from any thread; they only
append to an inbox under a lock. Everything else, every notification included, happens in
``tick`` and ``shutdown``, which must be called from one thread (the runner's). That single
owner is what makes the notification guarantees hold without locking the tasks.

Scheduling rules:
* A new task runs at once if the running task is interruptible by it (the running task is
  interrupted and pushed on the interrupt stack); otherwise it is inserted into the pending
  queue before the first pending task it could interrupt (so equal tasks stay FIFO).
* When the running slot is free, the head of the pending queue starts if the task on top of
  the interrupt stack is interruptible by it; otherwise the top of the stack resumes
  (interrupted tasks resume most recent first).
"""
import collections
import logging
import threading
import time

from iana_controller.task import Outcome, TaskState

_LOG = logging.getLogger("iana_controller")


class TaskSnapshot(collections.namedtuple("TaskSnapshot", "id type_name description state created")):
    """What the task list shows of one task."""


class TaskSystem:
    def __init__(self, update_interval, clock=time.monotonic, log=_LOG, on_change=None, on_finished=None):
        """update_interval [s]: the fixed update period, used to flag overrunning updates.

        clock: monotonic seconds, only to measure how long an update took.
        on_change(snapshots): called after a tick or shutdown that changed the task list.
        on_finished(task): called after a task got its Shutdown notification.
        A task that ends by itself (not cancelled, not shut down) hands over its follow_ups().
        """
        if not update_interval > 0.0:
            raise ValueError("update_interval must be > 0, got %r" % (update_interval,))
        self.update_interval = float(update_interval)
        self._clock = clock
        self._log = log
        self._on_change = on_change
        self._on_finished = on_finished
        self._inbox_lock = threading.Lock()
        self._inbox = collections.deque()
        self._next_id = 1
        self._closed = False
        self._running = None
        self._interrupted = []  # stack, top is the last element
        self._pending = []
        self._changed = False

    # ------------------------------------------------------------------ any thread
    def submit(self, task, now):
        """Queue a new task; returns its id, or None after shutdown."""
        with self._inbox_lock:
            if self._closed:
                self._log.warning("task system is shut down, dropping %s" % task.type_name)
                return None
            task.id = self._next_id
            self._next_id += 1
            task.created = now
            self._inbox.append(("task", task))
            return task.id

    def post(self, function):
        """Run function(now) on the task thread at the next tick (events for tasks go this way)."""
        with self._inbox_lock:
            if not self._closed:
                self._inbox.append(("call", function))

    def cancel(self, task_id, reason="cancelled"):
        with self._inbox_lock:
            if not self._closed:
                self._inbox.append(("cancel", (task_id, reason)))

    # ------------------------------------------------------------------ task thread
    def find(self, task_id):
        for task in self._all_tasks():
            if task.id == task_id:
                return task
        return None

    def tasks(self):
        """Every admitted task, in task-list order (running, interrupted newest first, pending)."""
        return list(self._all_tasks())

    def snapshot(self):
        return [TaskSnapshot(t.id, t.type_name, t.description, t.state, t.created) for t in self._all_tasks()]

    def tick(self, now):
        """One cycle: handle the inbox, reap, fill the running slot, update the running task."""
        self._drain_inbox(now)
        self._settle(now)
        task = self._running
        if task is not None:
            started = self._clock()
            self._notify(task, "on_update", now)
            took = self._clock() - started
            if took > self.update_interval:
                self._log.warning(
                    "%s update took %.3f s, longer than the update interval of %.3f s"
                    % (self._label(task), took, self.update_interval))
            self._settle(now)
        self._publish_if_changed()

    def shutdown(self, now):
        """Controlled shutdown: every task not yet shut down gets exactly one Shutdown."""
        with self._inbox_lock:
            self._closed = True
            never_admitted = [item for kind, item in self._inbox if kind == "task"]
            self._inbox.clear()
        for task in list(self._all_tasks()) + never_admitted:
            self._finish(task, now, Outcome(False, "task system shut down", cancelled=True), follow_up=False)
        self._publish_if_changed()

    # ------------------------------------------------------------------ internals
    def _all_tasks(self):
        if self._running is not None:
            yield self._running
        for task in reversed(self._interrupted):
            yield task
        for task in self._pending:
            yield task

    def _drain_inbox(self, now):
        # Posted functions may submit or cancel; those items are handled in this same tick.
        while True:
            with self._inbox_lock:
                if not self._inbox:
                    return
                kind, item = self._inbox.popleft()
            if kind == "task":
                self._admit(item, now)
            elif kind == "call":
                try:
                    item(now)
                except Exception as error:  # an event handler bug must not stop the robot
                    self._log.error("event handler failed: %r" % (error,))
            else:
                task_id, reason = item
                task = self.find(task_id)
                if task is None:
                    self._log.warning("cannot cancel task %s: no such task" % task_id)
                else:
                    self._finish(task, now, Outcome(False, reason, cancelled=True), follow_up=False)

    def _admit(self, task, now):
        self._changed = True
        self._log.info("%s queued: %s" % (self._label(task), task.description))
        current = self._running
        if current is None and self._interrupted:
            current = self._interrupted[-1]
        if current is None or self._may_interrupt(current, task):
            if self._running is not None:
                self._interrupt(self._running, now, by=task)
            self._start(task, now)
            return
        for index, waiting in enumerate(self._pending):
            if self._may_interrupt(waiting, task):
                self._pending.insert(index, task)
                return
        self._pending.append(task)

    def _settle(self, now):
        """Reap a terminated running task and fill the running slot until something runs."""
        while True:
            if self._running is not None and self._running.terminated:
                self._finish(self._running, now, None, follow_up=True)
            if self._running is not None or not (self._pending or self._interrupted):
                return
            top = self._interrupted[-1] if self._interrupted else None
            if self._pending and (top is None or self._may_interrupt(top, self._pending[0])):
                self._start(self._pending.pop(0), now)
            else:
                self._resume(self._interrupted.pop(), now)

    def _start(self, task, now):
        self._changed = True
        self._running = task
        task.state = TaskState.RUNNING
        self._log.info("%s started" % self._label(task))
        self._notify(task, "on_start", now)

    def _interrupt(self, task, now, by):
        self._changed = True
        self._running = None
        task.state = TaskState.INTERRUPTED
        self._interrupted.append(task)
        self._log.info("%s interrupted by %s" % (self._label(task), self._label(by)))
        self._notify(task, "on_interrupt", now)
        if task.terminated:  # the interrupt notification failed: it will never resume
            self._finish(task, now, None, follow_up=False)

    def _resume(self, task, now):
        self._changed = True
        self._running = task
        task.state = TaskState.RUNNING
        self._log.info("%s resumed" % self._label(task))
        self._notify(task, "on_resume", now)

    def _finish(self, task, now, outcome, follow_up):
        if task.state == TaskState.SHUTDOWN:
            return
        self._changed = True
        if outcome is not None:
            task.terminate(outcome.succeeded, outcome.reason, outcome.cancelled)
        if task is self._running:
            self._running = None
        elif task in self._interrupted:
            self._interrupted.remove(task)
        elif task in self._pending:
            self._pending.remove(task)
        task.state = TaskState.SHUTDOWN
        result = task.outcome
        if result.succeeded:
            self._log.info("%s shut down: succeeded" % self._label(task))
        else:
            self._log.warning("%s shut down: %s" % (self._label(task), result.reason or "failed"))
        self._notify(task, "on_shutdown", now)
        if self._on_finished is not None:
            try:
                self._on_finished(task)
            except Exception as error:
                self._log.error("on_finished callback failed: %r" % (error,))
        if follow_up:
            # Admitted at once, so an interrupted task is not resumed only to be interrupted again.
            for successor in self._safe_follow_ups(task):
                with self._inbox_lock:
                    successor.id = self._next_id
                    self._next_id += 1
                successor.created = now
                self._admit(successor, now)

    def _safe_follow_ups(self, task):
        try:
            return list(task.follow_ups())
        except Exception as error:
            self._log.error("%s follow_ups failed: %r" % (self._label(task), error))
            return []

    def _may_interrupt(self, task, by):
        try:
            return bool(task.interruptible_by(by))
        except Exception as error:
            self._log.error("%s interruptible_by failed: %r" % (self._label(task), error))
            return False

    def _notify(self, task, hook, now):
        try:
            getattr(task, hook)(now)
        except Exception as error:  # a failing task ends; the controller keeps running
            self._log.error("%s %s raised %r" % (self._label(task), hook, error))
            task.terminate(False, "%s failed: %s" % (hook, error))

    def _publish_if_changed(self):
        if self._changed and self._on_change is not None:
            self._changed = False
            try:
                self._on_change(self.snapshot())
            except Exception as error:
                self._log.error("on_change callback failed: %r" % (error,))
        self._changed = False

    @staticmethod
    def _label(task):
        return "%s#%s" % (task.type_name, task.id)
