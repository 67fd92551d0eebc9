"""The test robot speaks the rosbridge v2 protocol itself: each operation from a raw websocket
client (JSON by hand, as in ROSBRIDGE_PROTOCOL.md) and from roslibpy."""

from __future__ import annotations

import json
import threading

import pytest
from websockets.sync.client import connect

roslibpy = pytest.importorskip("roslibpy")


def exchange(url, *messages, until=lambda m: True, limit=50):
    """Send ``messages``; return the first reply for which ``until`` holds."""
    with connect(url, open_timeout=5) as ws:
        for m in messages:
            ws.send(json.dumps(m))
        for _ in range(limit):
            reply = json.loads(ws.recv(timeout=5))
            if until(reply):
                return reply
    raise AssertionError("no such reply")


def test_call_service_answers_with_service_response_and_id(robot):
    reply = exchange(robot.server.url, {"op": "call_service", "id": "c1", "service": "/rosapi/topic_type",
                                        "args": {"topic": "/amcl_pose"}},
                     until=lambda m: m["op"] == "service_response")
    assert reply == {"op": "service_response", "service": "/rosapi/topic_type", "id": "c1",
                     "values": {"type": "geometry_msgs/msg/PoseWithCovarianceStamped"}, "result": True}


def test_an_unknown_service_fails_with_result_false(robot):
    reply = exchange(robot.server.url, {"op": "call_service", "id": "c2", "service": "/nope"},
                     until=lambda m: m["op"] == "service_response")
    assert reply["result"] is False and reply["id"] == "c2"


def test_subscribe_gets_the_robots_pose_published(robot):
    reply = exchange(robot.server.url, {"op": "subscribe", "id": "s1", "topic": "/amcl_pose",
                                        "type": "geometry_msgs/msg/PoseWithCovarianceStamped"},
                     until=lambda m: m["op"] == "publish")
    assert reply["topic"] == "/amcl_pose"
    assert reply["msg"]["pose"]["pose"]["position"]["y"] == pytest.approx(robot.room.robot_position[1])


def test_subscribing_with_the_wrong_type_is_an_error_status(robot):
    reply = exchange(robot.server.url, {"op": "subscribe", "id": "s2", "topic": "/amcl_pose", "type": "std_msgs/msg/String"},
                     until=lambda m: m["op"] == "status")
    assert reply["level"] == "error" and "PoseWithCovarianceStamped" in reply["msg"]


def test_advertise_then_publish_reaches_the_robot(robot):
    exchange(robot.server.url, {"op": "advertise", "topic": "/tablet/text", "type": "std_msgs/msg/String"},
             {"op": "publish", "topic": "/tablet/text", "msg": {"data": "B 12"}},
             {"op": "call_service", "id": "sync", "service": "/rosapi/get_time"},
             until=lambda m: m.get("id") == "sync")
    assert robot.room.tablet == "B 12"


def test_publishing_on_a_topic_that_does_not_exist_is_an_error_status(robot):
    reply = exchange(robot.server.url, {"op": "publish", "topic": "/nowhere", "msg": {}}, until=lambda m: m["op"] == "status")
    assert reply["level"] == "error"


def _goal(goal_id, x=1.0, y=1.0, feedback=True):
    return {"op": "send_action_goal", "id": goal_id, "action": "/navigate_to_pose",
            "action_type": "nav2_msgs/action/NavigateToPose", "feedback": feedback,
            "args": {"pose": {"header": {"frame_id": "map"}, "pose": {"position": {"x": x, "y": y, "z": 0.0},
                                                                      "orientation": {"w": 1.0}}}}}


def test_an_action_goal_sends_feedback_then_its_result_and_the_base_moves(robot):
    seen = []
    reply = exchange(robot.server.url, _goal("g1", 0.2, 0.3),
                     until=lambda m: seen.append(m["op"]) or m["op"] == "action_result", limit=500)
    assert "action_feedback" in seen
    assert reply["id"] == "g1" and reply["status"] == 4 and reply["result"] is True
    assert robot.room.robot_position == pytest.approx((0.2, 0.3))


def test_cancel_action_goal_ends_the_goal_canceled(robot):
    reply = exchange(robot.server.url, _goal("g2", 5.0, 5.0),
                     {"op": "cancel_action_goal", "id": "g2", "action": "/navigate_to_pose"},
                     until=lambda m: m["op"] == "action_result")
    assert reply["status"] == 5


@pytest.mark.parametrize(("fault", "status", "result"), [("reject", 0, False), ("abort", 6, True)])
def test_scripted_faults_end_goals_as_rosbridge_does(robot, fault, status, result):
    robot.fault("/navigate_to_pose", fault)
    reply = exchange(robot.server.url, _goal("g3"), until=lambda m: m["op"] == "action_result")
    assert (reply["status"], reply["result"]) == (status, result)


def test_a_goal_to_an_action_of_another_type_is_refused(robot):
    reply = exchange(robot.server.url, {**_goal("g4"), "action_type": "move_base_msgs/MoveBaseAction"},
                     until=lambda m: m["op"] == "action_result")
    assert reply["result"] is False


def test_ros1_actionlib_goal_over_topics(rosbridge_robot, bingo):
    robot = rosbridge_robot.SimulatedRobot(ros=1)
    robot.start()
    robot.attach(rosbridge_robot.standalone_room(bingo))
    try:
        reply = exchange(robot.server.url,
                         {"op": "subscribe", "topic": "/move_base/result", "type": "move_base_msgs/MoveBaseActionResult"},
                         {"op": "advertise", "topic": "/move_base/goal", "type": "move_base_msgs/MoveBaseActionGoal"},
                         {"op": "publish", "topic": "/move_base/goal", "msg": {
                             "goal_id": {"id": "r1"}, "goal": {"target_pose": {"pose": {"position": {"x": 0.1, "y": 0.2}}}}}},
                         until=lambda m: m["op"] == "publish" and m["topic"] == "/move_base/result", limit=500)
        assert reply["msg"]["status"] == {"goal_id": {"id": "r1"}, "status": 3}
    finally:
        robot.close()


# the same operations from roslibpy -------------------------------------------------------
@pytest.fixture
def ros(robot):
    client = roslibpy.Ros("127.0.0.1", int(robot.server.url.rsplit(":", 1)[1]), transport=roslibpy.comm.TRANSPORT_ASYNCIO)
    client.run(5)
    yield client
    client.close()


def test_roslibpy_service_topic_and_action(ros, robot):
    assert "/amcl_pose" in ros.get_topics()
    heard = threading.Event()
    roslibpy.Topic(ros, "/amcl_pose", "geometry_msgs/msg/PoseWithCovarianceStamped").subscribe(lambda m: heard.set())
    assert heard.wait(5)
    roslibpy.Topic(ros, "/tablet/text", "std_msgs/msg/String").publish(roslibpy.Message({"data": "hello"}))
    client = roslibpy.ActionClient(ros, "/navigate_to_pose", "nav2_msgs/action/NavigateToPose")
    done, feedback = threading.Event(), []
    results = []
    goal_id = client.send_goal(roslibpy.Goal(_goal("x", 0.1, 0.1)["args"]), lambda r: (results.append(r), done.set()),
                               feedback.append, lambda e: (results.append(e), done.set()))
    assert goal_id and done.wait(5)
    assert results[0]["status"].value == 4 and feedback
    assert robot.room.tablet == "hello"
