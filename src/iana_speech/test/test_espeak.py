"""espeak-ng for real: WAV files of plausible length, literal text, no shell, cancellation."""
import os
import shutil
import subprocess
import threading
import time

import pytest

from iana_speech.espeak import EspeakEngine, wav_duration

pytestmark = pytest.mark.skipif(shutil.which("espeak-ng") is None, reason="Debian package espeak-ng missing")

VOICES = {"de": "de", "en": "en-us"}


@pytest.fixture
def engine():
    return EspeakEngine(VOICES, rate_wpm=160)


def synthesise(engine, tmp_path, text, language="de", name="out.wav"):
    result = engine.to_wav(text, language, str(tmp_path / name), threading.Event())
    assert result.ok, result.message
    assert result.duration == pytest.approx(wav_duration(result.wav_path))
    return result


def test_a_sentence_becomes_a_wav_of_plausible_length(engine, tmp_path):
    result = synthesise(engine, tmp_path, "Hallo, ich bin IANA, dein Assistent.")
    # Six words at 160 words per minute are ~2.3 s; anything between 1 and 6 s is speech.
    assert 1.0 < result.duration < 6.0
    assert os.path.getsize(result.wav_path) > 20000


def test_longer_text_gives_longer_audio_and_english_works(engine, tmp_path):
    short = synthesise(engine, tmp_path, "Hello.", "en", "short.wav")
    long = synthesise(engine, tmp_path, "Hello. " * 10, "en", "long.wav")
    assert long.duration > 5 * short.duration


def test_shell_syntax_is_spoken_literally_and_never_executed(engine, tmp_path):
    marker_dir = tmp_path / "markers"
    marker_dir.mkdir()
    canary = marker_dir / "canary"
    canary.write_text("still here")
    evil = ('"; touch {d}/semicolon; " \'$(touch {d}/subshell)\' `touch {d}/backtick` && touch {d}/and '
            '| rm -f {d}/canary; -w {d}/option.wav').format(d=marker_dir)
    result = synthesise(engine, tmp_path, evil)
    assert sorted(os.listdir(marker_dir)) == ["canary"]
    assert canary.read_text() == "still here"
    # Every word of it was read out: far longer than the few words a shell would leave.
    baseline = synthesise(engine, tmp_path, "touch", name="word.wav")
    assert result.duration > 10 * baseline.duration


def test_text_that_looks_like_options_is_not_parsed_as_options(engine, tmp_path):
    target = tmp_path / "hijacked.wav"
    result = synthesise(engine, tmp_path, "-w %s --version" % target)
    assert not target.exists() and result.duration > 1.0


def test_the_text_goes_to_stdin_and_never_into_the_argument_list(engine, tmp_path, monkeypatch):
    seen = {}
    real_popen = subprocess.Popen

    def spy(argv, **kwargs):
        seen["argv"], seen["shell"] = argv, kwargs.get("shell")
        return real_popen(argv, **kwargs)

    monkeypatch.setattr(subprocess, "Popen", spy)
    text = "geheim $(id) ; ls"
    synthesise(engine, tmp_path, text)
    assert isinstance(seen["argv"], list) and seen["shell"] is False
    assert not any(text in arg or "geheim" in arg for arg in seen["argv"])
    assert "--stdin" in seen["argv"]


def test_cancel_stops_speaking_and_leaves_no_partial_file(engine, tmp_path):
    cancel = threading.Event()
    threading.Timer(0.1, cancel.set).start()
    started = time.monotonic()
    result = engine.to_wav("Eins zwei drei vier fünf. " * 400, "de", str(tmp_path / "long.wav"), cancel)
    assert result.cancelled and not result.ok
    assert time.monotonic() - started < 5.0
    assert os.listdir(tmp_path) == []


def test_configured_voices_exist_and_a_wrong_one_is_reported(engine):
    assert engine.voice_problem("de") is None and engine.voice_problem("en") is None
    wrong = EspeakEngine({"xx": "xx"}, 160)
    assert "does not exist" in wrong.voice_problem("xx")


def test_an_unknown_voice_fails_the_utterance_with_espeaks_reason(tmp_path):
    wrong = EspeakEngine({"xx": "xx"}, 160)
    result = wrong.to_wav("Hallo", "xx", str(tmp_path / "x.wav"), threading.Event())
    assert not result.ok and "does not exist" in result.message
    assert os.listdir(tmp_path) == []


def test_a_missing_program_is_an_error_not_a_crash(tmp_path):
    broken = EspeakEngine(VOICES, 160, executable=str(tmp_path / "no-espeak"))
    result = broken.to_wav("Hallo", "de", str(tmp_path / "x.wav"), threading.Event())
    assert not result.ok and "No such file" in result.message
    played = broken.play("Hallo", "de", threading.Event())
    assert not played.ok


def test_playing_without_a_sound_device_reports_an_audio_failure(engine, monkeypatch, tmp_path):
    # No PulseAudio server and an ALSA configuration that names no card: the CI situation.
    monkeypatch.setenv("PULSE_SERVER", "unix:%s/none" % tmp_path)
    monkeypatch.setenv("ALSA_CONFIG_PATH", str(tmp_path / "asound.conf"))
    (tmp_path / "asound.conf").write_text("")
    result = engine.play("Hallo", "de", threading.Event())
    assert result.audio_failed and not result.ok
