"""The *Robot* choice on the Facilitate and Teach pages, against the rosbridge test robot: the
check's result in plain words, and teaching on the robot over the wire."""

from __future__ import annotations

import pytest
from playwright.sync_api import expect

from tangy_bt.navigation.floor_plan import default_room_text

pytest.importorskip("roslibpy")


@pytest.fixture
def facility_robot(app, bingo):
    """The test robot on 127.0.0.1 (a Bingo room on its own clock), and the facility's profile of it."""
    from tangy_bt.ros import fake_robot as rb

    robot = rb.SimulatedRobot(ros=2)
    robot.start()
    robot.attach(rb.standalone_room(bingo))
    app.facility.mkdir(parents=True, exist_ok=True)
    (app.facility / "robot.toml").write_text(robot.profile_toml())
    (app.facility / "room.toml").write_text(default_room_text())  # a robot plays in its facility's room
    yield robot
    robot.close()


def choose_robot(page, name: str) -> None:
    page.get_by_label("Robot", exact=True).click()
    page.get_by_role("option", name=name).click()


def test_choosing_the_facilitys_robot_checks_it_and_says_so_in_words(page, app, facility_robot):
    page.goto(app.url)
    choose_robot(page, "This facility's robot (robot.toml)")
    expect(page.get_by_text("The robot is ready: all")).to_be_visible()
    expect(page.get_by_text("On the robot, Tangy goes to the seats of this facility's own room")).to_be_visible()
    (app.facility / "robot.toml").write_text(facility_robot.profile_toml(
        tablet='topic = "/no_tablet"\ntype = "std_msgs/msg/String"'))
    page.get_by_role("button", name="Check the robot").click()
    expect(page.get_by_text("The robot is not ready: missing tablet: topic /no_tablet")).to_be_visible()
    choose_robot(page, "The simulated room")
    expect(page.get_by_text("The robot is")).to_have_count(0)


def test_a_teacher_teaches_on_the_facilitys_robot_over_the_wire(page, app, facility_robot):
    page.goto(f"{app.url}/teach")
    page.get_by_label("Your name (saved with every demonstration)").fill("Ann")
    choose_robot(page, "This facility's robot (robot.toml)")
    expect(page.get_by_text("The robot is ready: all")).to_be_visible()
    page.get_by_role("button", name="Start teaching").click()
    expect(page.get_by_text("Teaching Bingo as Ann")).to_be_visible()
    page.get_by_role("button", name="Greet players", exact=True).click()
    expect(page.get_by_text("#1: Greet players", exact=True)).to_be_visible()
    assert any(b.get("command", {}).get("behavior") == "greet" for b in facility_robot.behaviors)
