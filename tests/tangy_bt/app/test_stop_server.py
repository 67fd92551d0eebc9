"""The emergency stop's own endpoint and the dead man's switch, with no web server's event loop
involved at all: the endpoint's thread acts on the game's session directly."""

from __future__ import annotations

import json
import time
import urllib.error
import urllib.request

import pytest

from tangy_bt.app.live import GameRequest
from tangy_bt.app.security import session_token
from tangy_bt.app.state import AppSettings, AppState
from tangy_bt.app.stop_server import StopServer

APP_PORT = 8080


@pytest.fixture
def state(registry, tmp_path):
    shared = AppState(registry, AppSettings(store=tmp_path / "s.db", facility=tmp_path / "facility",
                                            contact_seconds=1.0))
    yield shared
    shared.close()


@pytest.fixture
def endpoint(state):
    def start(passphrase: str | None = None, host: str = "127.0.0.1") -> StopServer:
        server = StopServer(state, host=host, port=0, app_port=APP_PORT, passphrase=passphrase).start()
        started.append(server)
        return server

    started: list[StopServer] = []
    yield start
    for server in started:
        server.close()


def post(server: StopServer, path: str, **headers: str) -> tuple[int, dict]:
    request = urllib.request.Request(f"http://127.0.0.1:{server.port}{path}", method="POST", headers=headers)
    try:
        with urllib.request.urlopen(request, timeout=10) as answer:
            return answer.status, json.loads(answer.read())
    except urllib.error.HTTPError as error:
        return error.code, json.loads(error.read())


def wait_for(condition, seconds: float = 10.0) -> None:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if condition():
            return
        time.sleep(0.05)
    raise AssertionError("condition never met")


def test_a_stop_through_the_endpoint_stops_the_running_game_and_says_it_was_confirmed(state, endpoint):
    server = endpoint()
    game = state.start_game(GameRequest("bingo"))
    wait_for(lambda: game.session.events.of_type("behavior"))
    status, answer = post(server, "/stop")
    assert status == 200 and answer["stopped"], answer
    assert game.console().estop, "the switch is set at once"
    if not answer["confirmed"]:  # the tick was still synthesising speech: confirmed right after it
        assert "retrying" in answer["message"]
        wait_for(lambda: post(server, "/contact")[1]["stop"]["confirmed"])
    assert "Tangy has stopped" in post(server, "/contact")[1]["stop"]["message"]
    wait_for(lambda: game.session.root.tip().name == "Hold still")


def test_the_endpoint_refuses_another_host_a_foreign_origin_and_in_passphrase_mode_a_missing_key(state, endpoint):
    game = state.start_game(GameRequest("bingo"))
    open_server = endpoint()
    assert post(open_server, "/stop", Host="rebound.example.com")[0] == 403  # DNS rebinding
    assert post(open_server, "/stop", Origin="http://evil.example")[0] == 403
    assert post(open_server, "/stop", Origin=f"http://127.0.0.1:{APP_PORT + 1}")[0] == 403
    guarded = endpoint(passphrase="blue-teapot-42")
    assert post(guarded, "/stop")[0] == 401
    assert post(guarded, "/stop?key=wrong")[0] == 401
    assert post(guarded, "/contact", Cookie="tangy_key=nope")[0] == 401
    assert not game.console().estop, "no refused request stopped anything"
    status, answer = post(guarded, "/stop", Cookie=f"tangy_key={session_token('blue-teapot-42')}", Origin=f"http://localhost:{APP_PORT}")
    assert status == 200 and answer["confirmed"]


def test_without_contact_the_game_pauses_says_why_and_does_not_resume_by_itself(state, endpoint):
    server = endpoint()
    game = state.start_game(GameRequest("bingo"))
    for _ in range(8):  # a page in contact: the game goes on
        assert post(server, "/contact")[0] == 200
        time.sleep(0.25)
    assert not game.console().paused
    wait_for(lambda: game.console().paused, seconds=5)
    assert game.pause_reason == "no page has been in contact for 1 s"
    assert any("no page has been in contact for 1 s" in line for line in game.transcript())
    post(server, "/contact")  # a page is back: it is still paused until a caregiver resumes
    time.sleep(1.5)
    assert game.console().paused and game.running
    game.set_paused(False)
    assert not game.console().paused and game.pause_reason is None


def test_release_through_the_endpoint_lets_the_stopped_game_go_on_and_is_guarded_like_the_stop(state, endpoint):
    server = endpoint()
    game = state.start_game(GameRequest("bingo"))
    wait_for(lambda: game.session.events.of_type("behavior"))
    assert post(server, "/stop")[0] == 200 and game.console().estop
    assert post(server, "/release", Origin="http://evil.example")[0] == 403
    assert post(server, "/release", Host="rebound.example.com")[0] == 403
    assert game.console().estop, "a refused release released nothing"
    status, answer = post(server, "/release")
    assert status == 200 and answer["released"], answer
    assert not game.console().estop
    assert post(endpoint(passphrase="blue-teapot-42"), "/release")[0] == 401


def test_a_page_gone_before_its_answer_is_written_is_not_a_traceback_in_the_apps_console():
    """A tab closed while its heartbeat was answered: the stdlib printed a BrokenPipeError stack
    under the caregiver's app (seen under load in the closing-tab browser test)."""
    import io

    from tangy_bt.app.stop_server import _Handler

    class Gone(io.RawIOBase):
        def write(self, data):
            raise BrokenPipeError(32, "Broken pipe")

    handler = _Handler.__new__(_Handler)  # not served: only its answer is under test
    handler.wfile, handler.request_version, handler.requestline = Gone(), "HTTP/1.1", "POST /contact HTTP/1.1"
    handler.command, handler.close_connection = "POST", False
    handler.headers = {}
    handler._send(200, {"contact": True})
    assert handler.close_connection
