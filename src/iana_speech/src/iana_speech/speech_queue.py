"""Speaks requests one after another on a worker thread; any request can be cancelled."""
import collections
import logging
import threading
from dataclasses import dataclass

from iana_speech.espeak import SpeakResult

_LOG = logging.getLogger("iana_speech")


@dataclass
class Request:
    key: object        # the caller's id (the action goal id)
    text: str
    language: str


class SpeechQueue:
    def __init__(self, speak, on_start, on_done, max_queued, log=_LOG):
        """speak(text, language, cancel_event) -> SpeakResult; on_start(request) when speaking starts;
        on_done(request, SpeakResult) exactly once per accepted request."""
        self._speak = speak
        self._on_start = on_start
        self._on_done = on_done
        self._max_queued = int(max_queued)
        self._log = log
        self._lock = threading.Condition()
        self._queue = collections.deque()
        self._current = None
        self._current_cancel = None
        self._stopping = False
        self._thread = threading.Thread(target=self._work, name="speech_queue", daemon=True)

    def start(self):
        self._thread.start()

    def enqueue(self, request):
        """False if the queue is full (the caller rejects the request)."""
        with self._lock:
            if self._stopping or len(self._queue) >= self._max_queued:
                return False
            self._queue.append(request)
            self._lock.notify()
            return True

    def position(self, key):
        """0 while speaking, n > 0 while queued behind n - 1 others, None if unknown."""
        with self._lock:
            if self._current is not None and self._current.key == key:
                return 0
            for index, request in enumerate(self._queue):
                if request.key == key:
                    return index + 1
            return None

    def cancel(self, key):
        """Drops a queued request at once or stops the one being spoken; False if unknown."""
        dropped = None
        with self._lock:
            if self._current is not None and self._current.key == key:
                self._current_cancel.set()
                return True
            for request in self._queue:
                if request.key == key:
                    dropped = request
                    self._queue.remove(request)
                    break
        if dropped is None:
            return False
        self._finish(dropped, SpeakResult(False, cancelled=True, message="cancelled while queued"))
        return True

    def stop(self, timeout=5.0):
        with self._lock:
            self._stopping = True
            left = list(self._queue)
            self._queue.clear()
            if self._current_cancel is not None:
                self._current_cancel.set()
            self._lock.notify()
        for request in left:
            self._finish(request, SpeakResult(False, cancelled=True, message="speech node shutting down"))
        if self._thread.is_alive():
            self._thread.join(timeout)

    def _work(self):
        while True:
            with self._lock:
                while not self._queue and not self._stopping:
                    self._lock.wait()
                if self._stopping:
                    return
                request = self._queue.popleft()
                self._current = request
                self._current_cancel = threading.Event()
                cancel = self._current_cancel
            try:
                self._on_start(request)
                result = self._speak(request.text, request.language, cancel)
            except Exception as error:  # a broken engine must not kill the queue
                self._log.error("speaking %r failed: %r" % (request.text, error))
                result = SpeakResult(False, message="speech engine error: %s" % error)
            with self._lock:
                self._current = None
                self._current_cancel = None
            self._finish(request, result)

    def _finish(self, request, result):
        try:
            self._on_done(request, result)
        except Exception as error:
            self._log.error("on_done failed: %r" % (error,))
