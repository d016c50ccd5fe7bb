"""controller_node: ROS wiring of the task system (the only controller module that imports rospy)."""
import math
import threading
import time

import actionlib
import rospy
from actionlib_msgs.msg import GoalStatus as ActionlibStatus
from geometry_msgs.msg import PoseArray, PoseStamped
from std_msgs.msg import String, UInt32

import iana_msgs.msg as msg
import iana_msgs.srv as srv
from iana_controller.controller import Controller, ControllerConfig, Ports
from iana_controller.frame_log import FrameLog
from iana_controller.phrases import PhraseBook
from iana_controller.ports import (
    ActionPort, GoalHandle, GoalStatus, MapLabel, PendingStore, PersonStore, Pose, StoreResult)
from iana_controller.runner import FixedRateRunner
from iana_controller.task_system import TaskSystem


class RosLog:
    info = staticmethod(rospy.loginfo)
    warning = staticmethod(rospy.logwarn)
    error = staticmethod(rospy.logerr)


# ------------------------------------------------------------------------------- actions
class RosActionPort(ActionPort):
    def __init__(self, name, action_type, to_goal, judge):
        """to_goal(core goal) -> ROS goal; judge(result) -> (succeeded, message) for a SUCCEEDED goal."""
        self.name = name
        self.client = actionlib.ActionClient(name, action_type)
        self.to_goal = to_goal
        self.judge = judge

    def connected(self):
        """wait_for_server's test without its loop, so the task thread never blocks."""
        status = self.client.last_status_msg
        if status is None:
            return False
        server = status._connection_header["callerid"]
        client = self.client
        if not (client.pub_goal.impl.has_connection(server) and client.pub_cancel.impl.has_connection(server)):
            return False
        return any(c.callerid_pub == server for c in self.client.result_sub.impl.connections)

    def send(self, goal):
        handle = RosGoalHandle(self, self.to_goal(goal))
        handle.status()  # goes out now if a server is connected, else at a later poll
        return handle


class RosGoalHandle(GoalHandle):
    """Sends its goal only once a server is connected: a goal published before that is lost."""

    def __init__(self, port, goal):
        self._port = port
        self._goal = goal
        self._handle = None
        self._message = ""
        self._final = None

    def status(self):
        if self._final is not None:
            return self._final
        if self._handle is None:
            if not self._port.connected():
                return GoalStatus.WAITING
            self._handle = self._port.client.send_goal(self._goal)
            return GoalStatus.ACTIVE
        comm = self._handle.get_comm_state()
        if comm == actionlib.CommState.LOST:  # the server forgot the goal (restarted)
            self._message = "the action server lost the goal"
            self._final = GoalStatus.FAILED
            return self._final
        if comm == actionlib.CommState.DONE:
            terminal = self._handle.get_goal_status()
            result = self._handle.get_result()
            if terminal == ActionlibStatus.SUCCEEDED and result is not None:
                succeeded, self._message = self._port.judge(result)
            else:
                succeeded = False
                self._message = (getattr(result, "error_message", "") or self._handle.get_goal_status_text()
                                 or "goal ended in state %d" % terminal)
            self._final = GoalStatus.SUCCEEDED if succeeded else GoalStatus.FAILED
            return self._final
        return GoalStatus.ACTIVE if self._port.connected() else GoalStatus.WAITING

    @property
    def message(self):
        return self._message

    def cancel(self):
        if self._handle is not None and self._final is None:
            try:
                self._handle.cancel()
            except Exception as error:  # e.g. publishers closed during shutdown
                rospy.logwarn("could not cancel %s goal: %r" % (self._port.name, error))
        self._final = self._final or GoalStatus.FAILED


def judge_by_codes(ok_codes):
    def judge(result):
        if result.error_code in ok_codes:
            return True, ""
        return False, result.error_message or "error code %d" % result.error_code
    return judge


def pose_to_msg(pose):
    goal = PoseStamped()
    goal.header.frame_id = pose.frame_id
    goal.header.stamp = rospy.Time.now()
    goal.pose.position.x, goal.pose.position.y, goal.pose.position.z = pose.x, pose.y, pose.z
    o = goal.pose.orientation
    o.x, o.y, o.z, o.w = pose.qx, pose.qy, pose.qz, pose.qw
    return goal


def msg_to_pose(frame_id, p):
    return Pose(frame_id, p.position.x, p.position.y, p.position.z,
                p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w)


# ------------------------------------------------------------------------------- person store
class _PendingCall(PendingStore):
    def __init__(self, timeout):
        self._deadline = time.monotonic() + timeout
        self._result = None

    def set(self, result):
        self._result = result

    def done(self):
        if self._result is None and time.monotonic() > self._deadline:
            self._result = StoreResult(False, "add_person did not answer in time")
        return self._result is not None

    def result(self):
        return self._result


class RosPersonStore(PersonStore):
    """Calls add_person on a worker thread; the deadline in _PendingCall bounds the wait."""

    def __init__(self, service, timeout):
        self._service = service
        self._timeout = timeout

    def add(self, name, face_vectors):
        pending = _PendingCall(self._timeout)
        threading.Thread(target=self._call, args=(pending, name, face_vectors), daemon=True).start()
        return pending

    def _call(self, pending, name, face_vectors):
        try:
            rospy.wait_for_service(self._service, timeout=self._timeout)
            response = rospy.ServiceProxy(self._service, srv.AddPerson)(name=name, face_vectors=list(face_vectors))
            pending.set(StoreResult(response.success, response.message, response.person.id))
        except Exception as error:
            pending.set(StoreResult(False, "add_person failed: %s" % error))


# ------------------------------------------------------------------------------- node
def guarded(function):
    """Subscriber callbacks must never raise: log and drop the message instead."""
    def callback(message):
        try:
            function(message)
        except Exception as error:
            rospy.logerr("controller: dropped a %s message: %r" % (type(message).__name__, error))
    return callback


class ControllerNode:
    def __init__(self):
        rate = float(rospy.get_param("~update_rate", 10.0))
        if not (math.isfinite(rate) and rate > 0.0):
            raise ValueError("~update_rate must be > 0 Hz, got %r" % rate)
        config = ControllerConfig(float(rospy.get_param("~server_timeout_sec", 5.0)),
                                  float(rospy.get_param("~name_timeout_sec", 60.0)),
                                  bool(rospy.get_param("~read_signs_while_exploring", True)),
                                  float(rospy.get_param("~sign_dwell_sec", 6.0)),
                                  float(rospy.get_param("~sign_viewpoint_radius", 0.5)),
                                  int(rospy.get_param("~sign_max_reads", 3)),
                                  int(rospy.get_param("~sign_read_frames", 0)))
        if not (math.isfinite(config.sign_dwell) and config.sign_dwell >= 0.0
                and math.isfinite(config.sign_radius) and config.sign_radius > 0.0 and config.sign_max_reads >= 1
                and config.sign_frames >= 0):
            raise ValueError("~sign_dwell_sec must be >= 0 s, ~sign_viewpoint_radius > 0 m, ~sign_max_reads >= 1"
                             " and ~sign_read_frames >= 0")
        self._frames = FrameLog()
        phrases = PhraseBook(rospy.get_param("~language", "de"), rospy.get_param("~phrases"))
        store_timeout = float(rospy.get_param("~person_store_timeout_sec", 5.0))

        self._tasks_pub = rospy.Publisher("iana/controller/tasks", msg.TaskList, queue_size=1, latch=True)
        self._error_pub = rospy.Publisher("iana/controller/errors", String, queue_size=10)
        self._visited_pub = rospy.Publisher("iana/text_recognition/sign_viewpoint_visited", PoseStamped,
                                            queue_size=10)
        explore_ok = judge_by_codes({msg.ExploreResult.NONE, msg.ExploreResult.TIMEOUT,
                                     msg.ExploreResult.NO_FRONTIERS_LEFT})
        ports = Ports(
            explore=RosActionPort("iana/navigation/explore", msg.ExploreAction,
                                  lambda g: msg.ExploreGoal(time_allowance=rospy.Duration.from_sec(g.time_allowance)),
                                  explore_ok),
            explore_random=RosActionPort(
                "iana/navigation/explore_random", msg.ExploreRandomAction,
                lambda g: msg.ExploreRandomGoal(time_allowance=rospy.Duration.from_sec(g.time_allowance)),
                judge_by_codes({msg.ExploreRandomResult.NONE, msg.ExploreRandomResult.TIMEOUT})),
            go_to=RosActionPort("iana/navigation/go_to", msg.GoToAction,
                                lambda g: msg.GoToGoal(target_pose=pose_to_msg(g.pose)),
                                judge_by_codes({msg.GoToResult.NONE})),
            say=RosActionPort("iana/speech/say", msg.SayAction,
                              lambda g: msg.SayGoal(text=g.text, language=g.language),
                              judge_by_codes({msg.SayResult.NONE})),
            person_store=RosPersonStore("add_person", store_timeout),
            sign_visited=lambda pose: self._visited_pub.publish(pose_to_msg(pose)),
            frames_read_since=self._frames.count_since)
        self.system = TaskSystem(1.0 / rate, log=RosLog, on_change=self._publish_tasks,
                                 on_finished=lambda task: self.controller.task_finished(task))
        self.controller = Controller(self.system, ports, phrases, config, self._publish_error, log=RosLog)
        self._publish_tasks([])

        c, now = self.controller, rospy.get_time
        sub = rospy.Subscriber
        sub("iana/user_command/explore", msg.Explore, guarded(lambda m: c.explore(m.until.to_sec(), now())))
        sub("iana/user_command/explore_random", msg.ExploreRandom,
            guarded(lambda m: c.explore_random(m.until.to_sec(), now())))
        sub("iana/user_command/go_to", msg.GoTo,
            guarded(lambda m: c.go_to(msg_to_pose(m.target_pose.header.frame_id, m.target_pose.pose), now())))
        sub("iana/user_command/go_to_label", msg.GoToLabel, guarded(lambda m: c.go_to_label(m.label, now())))
        sub("iana/user_command/person_name", msg.PersonName, guarded(lambda m: c.person_name(m.person_id, m.name)))
        sub("iana/user_command/cancel", UInt32, guarded(lambda m: c.cancel(m.data)))
        sub("iana/person_detection/known/entered", msg.KnownPersonEntered,
            guarded(lambda m: c.known_person_entered(m.person.id, m.person.name, now())))
        sub("iana/person_detection/known/left", msg.KnownPersonLeft,
            guarded(lambda m: c.known_person_left(m.person.id, m.person.name, now())))
        sub("iana/person_detection/unknown/entered", msg.UnknownPersonEntered,
            guarded(lambda m: c.unknown_person_entered(m.person_id, list(m.face_vectors), now())))
        sub("iana/person_detection/unknown/left", msg.UnknownPersonLeft,
            guarded(lambda m: c.unknown_person_left(m.person_id, now())))
        sub("map_labels", msg.MapLabels, guarded(self._on_labels), queue_size=1)
        sub("iana/text_recognition/sign_viewpoints", PoseArray, guarded(self._on_sign_viewpoints), queue_size=1)
        sub("texts_in_image", msg.TextsInImage, guarded(lambda m: self._frames.add(m.header.stamp.to_sec())),
            queue_size=10)

    def _on_sign_viewpoints(self, message):
        frame = message.header.frame_id or "map"
        self.controller.sign_viewpoints([msg_to_pose(frame, p) for p in message.poses])

    def _on_labels(self, message):
        frame = message.header.frame_id or "map"
        self.controller.map_labels(
            [MapLabel(label.text, msg_to_pose(frame, label.approach_pose)) for label in message.labels])

    def _publish_tasks(self, snapshots):
        task_list = msg.TaskList()
        task_list.header.stamp = rospy.Time.now()
        for s in snapshots:
            task_list.tasks.append(msg.Task(id=s.id, type=s.type_name, description=s.description, state=int(s.state),
                                            created=rospy.Time.from_sec(max(0.0, s.created or 0.0))))
        self._tasks_pub.publish(task_list)

    def _publish_error(self, command, reason):
        self._error_pub.publish(String(data="%s: %s" % (command, reason)))

    def spin(self):
        stop = threading.Event()
        runner = FixedRateRunner(self.system, now=rospy.get_time, log=RosLog)
        worker = threading.Thread(target=runner.run, args=(lambda: stop.is_set() or rospy.is_shutdown(),),
                                  name="task_system")

        # Client shutdown hooks run before rospy closes its topics, so the final Shutdown
        # notifications can still cancel the running goals.
        def stop_worker():
            stop.set()
            worker.join(timeout=2.0)
        rospy.on_shutdown(stop_worker)
        worker.start()
        rospy.spin()


def main():
    rospy.init_node("controller_node")
    try:
        node = ControllerNode()
    except (KeyError, ValueError, TypeError, AttributeError) as error:  # a malformed yaml
        rospy.logfatal("controller_node: bad configuration: %r" % (error,))
        raise SystemExit(1)
    node.spin()
