"""Trivia's default behaviors, in the style of the paper's Table 1: what a recreation therapist
says and does when running a quiz for a group.

Speech and tablet text are templates a caregiver may edit; the game fills ``{number}``,
``{total}``, ``{category}``, ``{question}``, ``{a}``-``{d}``, ``{hint}``, ``{letter}``,
``{answer}``, ``{names}``, ``{scores}``, ``{joke}`` and ``{name}``. Gestures are key poses in
degrees, played within the 15 deg/s joint limit, so short gestures keep the game moving.
"""

from __future__ import annotations

from tangy_bt.behavior import BehaviorSpec, Gesture, waiting
from tangy_bt.help_requests import help_behaviors

WAVE = Gesture("wave hello", (
    {"right_shoulder_roll": 75, "right_shoulder_yaw": -80, "right_elbow": 65},
    {"right_shoulder_roll": 75, "right_shoulder_yaw": -80, "right_elbow": 35},
    {"right_shoulder_roll": 75, "right_shoulder_yaw": -80, "right_elbow": 65},
))
SHOW_TABLET = Gesture("open hand toward the tablet", (
    {"left_shoulder_pitch": 35, "left_shoulder_yaw": 25, "left_elbow": 55},
))
THINK = Gesture("hand to chin, thinking", (
    {"right_shoulder_pitch": 45, "right_elbow": 90},
))
CHEER = Gesture("both hands up", (
    {"left_shoulder_pitch": 110, "right_shoulder_pitch": 110, "left_shoulder_roll": 20, "right_shoulder_roll": 20},
))
OPEN_ARMS = Gesture("arms open, palms up", (
    {"left_shoulder_pitch": 40, "right_shoulder_pitch": 40, "left_shoulder_roll": 30, "right_shoulder_roll": 30,
     "left_elbow": 30, "right_elbow": 30},
))

JOKES = (
    "Why did the cookie go to the doctor? Because it felt crummy!",
    "What do you call a sleeping bull? A bulldozer!",
    "Why did the golfer bring two pairs of trousers? In case he got a hole in one!",
    "What did one plate say to the other? Dinner is on me!",
    "Why don't eggs tell jokes? They would crack each other up!",
    "What do you call a fish with no eyes? A fsh!",
)

DEFAULT_BEHAVIORS: tuple[BehaviorSpec, ...] = (
    BehaviorSpec("greet", "Greet players",
                 "Hello everyone! My name is Tangy. Let's play trivia! I will ask a question, and you hold up "
                 "the paddle with your answer: A, B, C or D.", WAVE, to_group=True),
    BehaviorSpec("ask_question", "Ask the next question",
                 "Question {number}, about {category}. {question} Is it A: {a}? B: {b}? C: {c}? Or D: {d}?",
                 SHOW_TABLET, tablet="{question}\nA {a}\nB {b}\nC {c}\nD {d}", to_group=True),
    waiting("wait_for_answers", "Wait for the players to hold up their answers", 10.0),
    BehaviorSpec("give_hint", "Give a hint", "Here is a hint: {hint}", THINK, tablet="Hint: {hint}", to_group=True),
    BehaviorSpec("repeat_question", "Repeat the question",
                 "Let me read it again. {question} A: {a}. B: {b}. C: {c}. D: {d}.", SHOW_TABLET,
                 tablet="{question}\nA {a}\nB {b}\nC {c}\nD {d}"),
    BehaviorSpec("reveal_answer", "Reveal the answer", "The answer is {letter}: {answer}!", SHOW_TABLET,
                 tablet="{letter}: {answer}", to_group=True),
    BehaviorSpec("praise_correct", "Praise the players who answered correctly",
                 "Well done, {names}! You got it right.", CHEER, to_group=True),
    BehaviorSpec("encourage", "Encourage after a wrong answer",
                 "That was a tricky one! Good try, everyone. Let's see how you do with the next one.", OPEN_ARMS,
                 to_group=True),
    BehaviorSpec("tell_joke", "Tell a joke", "Here's a joke for you. {joke}", THINK, to_group=True),
    *help_behaviors(),
    BehaviorSpec("say_goodbye", "Say goodbye with the scores",
                 "That was our last question. {scores} Thank you all for playing trivia with me. Goodbye!", WAVE,
                 tablet="{scores}", to_group=True),
)
