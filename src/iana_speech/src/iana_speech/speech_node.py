"""speech_node: the iana/speech/say action server (the only speech module that imports rospy)."""
import os
import threading

import actionlib
import rospy

import iana_msgs.msg as msg
from iana_speech import request_check
from iana_speech.espeak import EspeakEngine
from iana_speech.speaker import Speaker
from iana_speech.speech_queue import Request, SpeechQueue


class RosLog:
    info = staticmethod(rospy.loginfo)
    warning = staticmethod(rospy.logwarn)
    error = staticmethod(rospy.logerr)


def default_wav_directory():
    ros_home = os.environ.get("ROS_HOME") or os.path.join(os.path.expanduser("~"), ".ros")
    return os.path.join(ros_home, "iana_speech")


class SpeechNode:
    def __init__(self):
        self.voices = dict(rospy.get_param("~voices"))
        self.default_language = rospy.get_param("~default_language", "de")
        if self.default_language not in self.voices:
            raise ValueError("~default_language %r has no entry in ~voices" % self.default_language)
        self.max_text_length = int(rospy.get_param("~max_text_length", 500))
        engine = EspeakEngine(self.voices, rospy.get_param("~rate_wpm", 160),
                              executable=rospy.get_param("~executable", "espeak-ng"),
                              timeout_sec=float(rospy.get_param("~utterance_timeout_sec", 60.0)))
        for language in sorted(self.voices):
            problem = engine.voice_problem(language)
            if problem:  # keep running: the other voices work, and this one fails with a reason
                rospy.logerr("speech_node: %s" % problem)
        self.speaker = Speaker(engine, rospy.get_param("~mute", False),
                               rospy.get_param("~wav_directory", "") or default_wav_directory(),
                               rospy.get_param("~max_wav_files", 200), log=RosLog)
        self.utterances = rospy.Publisher("iana/speech/utterance", msg.Utterance, queue_size=20)
        self.handles = {}  # goal id -> ServerGoalHandle, shared by the action and queue threads
        self.handles_lock = threading.Lock()
        self.queue = SpeechQueue(self.speaker.speak, self._started, self._done,
                                 int(rospy.get_param("~max_queued", 20)), log=RosLog)
        self.server = actionlib.ActionServer("iana/speech/say", msg.SayAction, self._on_goal, self._on_cancel,
                                             auto_start=False)
        self.queue.start()
        self.server.start()
        rospy.on_shutdown(self.queue.stop)
        rospy.loginfo("speech_node: %s, voices %s" % (
            "muted, WAV files in %s" % self.speaker.wav_directory if self.speaker.mute else "playing sound",
            self.voices))

    def _on_goal(self, handle):
        goal = handle.get_goal()
        code, message, language = request_check.check_request(
            goal.text, goal.language, self.voices, self.default_language, self.max_text_length)
        if code != request_check.NONE:
            rospy.logwarn("say rejected: %s" % message)
            handle.set_rejected(msg.SayResult(error_code=code, error_message=message), message)
            return
        key = handle.get_goal_id().id
        # Accepted before it is queued: the worker may finish it at once, and actionlib only
        # lets an active goal succeed.
        handle.set_accepted()
        with self.handles_lock:
            self.handles[key] = handle
        if not self.queue.enqueue(Request(key, goal.text, language)):
            with self.handles_lock:
                del self.handles[key]
            rospy.logwarn("say rejected: speech queue is full")
            handle.set_aborted(msg.SayResult(error_code=request_check.INVALID_TEXT,
                                             error_message="speech queue is full"), "speech queue is full")
            return
        handle.publish_feedback(msg.SayFeedback(state="queued"))

    def _on_cancel(self, handle):
        self.queue.cancel(handle.get_goal_id().id)

    def _started(self, request):
        utterance = msg.Utterance(text=request.text, language=request.language)
        utterance.header.stamp = rospy.Time.now()
        self.utterances.publish(utterance)
        rospy.loginfo("say [%s]: %s" % (request.language, request.text))
        with self.handles_lock:
            handle = self.handles.get(request.key)
        if handle is not None:
            handle.publish_feedback(msg.SayFeedback(state="speaking"))

    def _done(self, request, result):
        with self.handles_lock:
            handle = self.handles.pop(request.key, None)
        if handle is None:
            return
        if result.ok:
            handle.set_succeeded(msg.SayResult(error_code=request_check.NONE, duration=result.duration))
        elif result.cancelled:
            handle.set_canceled(msg.SayResult(error_code=request_check.PREEMPTED, error_message=result.message,
                                              duration=result.duration))
        else:
            rospy.logerr("say failed: %s" % result.message)
            handle.set_aborted(msg.SayResult(error_code=request_check.ENGINE_FAILED, error_message=result.message),
                               result.message)


def main():
    rospy.init_node("speech_node")
    try:
        SpeechNode()
    except (KeyError, ValueError, TypeError, AttributeError) as error:  # a malformed yaml
        rospy.logfatal("speech_node: bad configuration: %r" % (error,))
        raise SystemExit(1)
    rospy.spin()
