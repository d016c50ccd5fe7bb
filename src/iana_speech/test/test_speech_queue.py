import threading
import time

from iana_speech.espeak import SpeakResult
from iana_speech.speech_queue import Request, SpeechQueue


class Recorder:
    def __init__(self):
        self.started, self.done = [], []

    def on_start(self, request):
        self.started.append(request.key)

    def on_done(self, request, result):
        self.done.append((request.key, result))


def wait(recorder, count):
    deadline = time.monotonic() + 5.0
    while len(recorder.done) < count and time.monotonic() < deadline:
        time.sleep(0.01)
    assert len(recorder.done) == count, recorder.done


def blocking_speak(gate):
    def speak(text, language, cancel):
        while not gate.is_set():
            if cancel.wait(0.01):
                return SpeakResult(False, cancelled=True, message="cancelled")
        return SpeakResult(True, duration=0.1)
    return speak


def test_requests_are_spoken_in_order_and_each_finishes_once():
    recorder = Recorder()
    queue = SpeechQueue(lambda t, l, c: SpeakResult(True, duration=len(t)), recorder.on_start, recorder.on_done, 10)
    queue.start()
    for key in range(5):
        assert queue.enqueue(Request(key, "x" * (key + 1), "de"))
    wait(recorder, 5)
    assert recorder.started == [0, 1, 2, 3, 4]
    assert [k for k, _ in recorder.done] == [0, 1, 2, 3, 4]
    assert [r.duration for _, r in recorder.done] == [1, 2, 3, 4, 5]
    queue.stop()


def test_cancel_while_queued_and_while_speaking():
    gate, recorder = threading.Event(), Recorder()
    queue = SpeechQueue(blocking_speak(gate), recorder.on_start, recorder.on_done, 10)
    queue.start()
    queue.enqueue(Request("a", "eins", "de"))
    queue.enqueue(Request("b", "zwei", "de"))
    deadline = time.monotonic() + 5.0
    while queue.position("a") != 0 and time.monotonic() < deadline:
        time.sleep(0.01)
    assert queue.position("a") == 0 and queue.position("b") == 1
    assert queue.cancel("b")
    assert queue.cancel("a")
    assert not queue.cancel("nope")
    wait(recorder, 2)
    assert {k: r.cancelled for k, r in recorder.done} == {"a": True, "b": True}
    assert recorder.started == ["a"]
    queue.stop()


def test_full_queue_refuses():
    gate, recorder = threading.Event(), Recorder()
    queue = SpeechQueue(blocking_speak(gate), recorder.on_start, recorder.on_done, 2)
    queue.start()
    accepted = [queue.enqueue(Request(i, "x", "de")) for i in range(6)]
    assert accepted.count(False) >= 3
    gate.set()
    queue.stop()


def test_engine_exceptions_fail_one_request_and_the_queue_goes_on():
    recorder = Recorder()

    def speak(text, language, cancel):
        if text == "boom":
            raise RuntimeError("engine exploded")
        return SpeakResult(True)

    queue = SpeechQueue(speak, recorder.on_start, recorder.on_done, 10)
    queue.start()
    queue.enqueue(Request(1, "boom", "de"))
    queue.enqueue(Request(2, "fine", "de"))
    wait(recorder, 2)
    assert not recorder.done[0][1].ok and "exploded" in recorder.done[0][1].message
    assert recorder.done[1][1].ok
    queue.stop()


def test_stop_finishes_every_waiting_request():
    gate, recorder = threading.Event(), Recorder()
    queue = SpeechQueue(blocking_speak(gate), recorder.on_start, recorder.on_done, 10)
    queue.start()
    for key in range(3):
        queue.enqueue(Request(key, "x", "de"))
    queue.stop()
    wait(recorder, 3)
    assert sorted(k for k, _ in recorder.done) == [0, 1, 2]
    assert all(r.cancelled for _, r in recorder.done)
    assert not queue.enqueue(Request(9, "x", "de"))
