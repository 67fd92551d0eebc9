"""The default Bingo behaviors of the paper's Table 1, with its speech.

Gestures here are key poses in degrees; the arm driver moves between them within the joint
speed limit, so a gesture's length follows from its amplitude.
"""

from __future__ import annotations

from tangy_bt.behavior import BehaviorSpec, Gesture
from tangy_bt.help_requests import help_behaviors

WAVE = Gesture("wave", (
    {"right_shoulder_roll": 80, "right_shoulder_yaw": -85, "right_elbow": 70},
    {"right_shoulder_roll": 80, "right_shoulder_yaw": -85, "right_elbow": 35},
    {"right_shoulder_roll": 80, "right_shoulder_yaw": -85, "right_elbow": 70},
    {"right_shoulder_roll": 80, "right_shoulder_yaw": -85, "right_elbow": 35},
))
POINT_TO_TABLET = Gesture("point to tablet", (
    {"right_shoulder_pitch": 40, "right_shoulder_yaw": -30, "right_elbow": 50},
))
GIGGLE = Gesture("hand to mouth and giggle", (
    {"right_shoulder_pitch": 60, "right_elbow": 110},
    {"right_shoulder_pitch": 60, "right_elbow": 100},
    {"right_shoulder_pitch": 60, "right_elbow": 110},
))
CELEBRATE = Gesture("both arms up, swaying", (
    {"left_shoulder_pitch": 160, "right_shoulder_pitch": 160, "left_shoulder_roll": 20, "right_shoulder_roll": 20},
    {"left_shoulder_pitch": 160, "right_shoulder_pitch": 160, "left_shoulder_roll": 35, "right_shoulder_roll": 5},
    {"left_shoulder_pitch": 160, "right_shoulder_pitch": 160, "left_shoulder_roll": 5, "right_shoulder_roll": 35},
    {"left_shoulder_pitch": 160, "right_shoulder_pitch": 160, "left_shoulder_roll": 20, "right_shoulder_roll": 20},
))

DEFAULT_BEHAVIORS: tuple[BehaviorSpec, ...] = (
    BehaviorSpec("greet", "Greet players",
                 "Hi! My name is Tangy. I am so excited to play Bingo with you today", WAVE, to_group=True),
    BehaviorSpec("tell_joke", "Tell a joke",
                 "Why wouldn't the shrimp share his treasure? Because he was a little shellfish", GIGGLE),
    BehaviorSpec("call_number", "Call out a Bingo number",
                 "The next number is: {number}", POINT_TO_TABLET, tablet="{number}", to_group=True),
    BehaviorSpec("encourage", "Encourage a player", "Wow, you are close to getting Bingo!"),
    BehaviorSpec("ask_remove_markers", "Ask a player to remove incorrectly marked numbers on Bingo card",
                 "Oops! You have some misplaced markers. Please remove these markers from the following "
                 "numbers on your card: {numbers}", POINT_TO_TABLET, tablet="{numbers}", with_player=True),
    BehaviorSpec("ask_mark_missing", "Ask a player to mark missing numbers on Bingo card",
                 "I think you have some missing markers. Can you place markers on the following spots? {numbers}",
                 tablet="{numbers}", with_player=True),
    BehaviorSpec("celebrate", "Celebrate a winning Bingo card", "Congratulations, you won Bingo!", CELEBRATE,
                 with_player=True),
    # Table 3 has no row after "ask to show card": the caregivers' next step was recorded as
    # if the robot had just arrived (rows 5-7), so asking keeps the robot's state (data/README.md).
    BehaviorSpec("ask_show_card", "Ask a player to show Bingo card", "Please move your Bingo card forward",
                 sets_robot_state=False, with_player=True),
    *help_behaviors("Navigate to a player who requires help", "Navigate to the front of the room"),
    BehaviorSpec("say_goodbye", "Say goodbye to players",
                 "Well that's it! Wasn't that fun? Thank you very much for playing Bingo with me. "
                 "I had so much fun! Goodbye!", WAVE, to_group=True),
)
