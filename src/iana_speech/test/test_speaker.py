import os
import threading

import pytest

from iana_speech.espeak import EspeakEngine, SpeakResult
from iana_speech.speaker import Speaker


class ListLog:
    def __init__(self):
        self.warnings = []

    def warning(self, text):
        self.warnings.append(text)

    info = error = warning


class FakeEngine:
    def __init__(self, audio=True):
        self.audio = audio
        self.played, self.written = [], []

    def play(self, text, language, cancel):
        self.played.append(text)
        if not self.audio:
            return SpeakResult(False, message="audio output failed: no card", audio_failed=True)
        return SpeakResult(True, duration=1.0)

    def to_wav(self, text, language, path, cancel):
        self.written.append(path)
        with open(path, "wb") as stream:
            stream.write(b"RIFF")
        return SpeakResult(True, duration=0.5, wav_path=path)


def test_mute_writes_files_and_plays_nothing(tmp_path):
    engine = FakeEngine()
    speaker = Speaker(engine, True, str(tmp_path / "wav"), 0)
    result = speaker.speak("Hallo", "de", threading.Event())
    assert result.wav_path.startswith(str(tmp_path / "wav")) and engine.played == []


def test_unmuted_plays(tmp_path):
    engine = FakeEngine()
    speaker = Speaker(engine, False, str(tmp_path), 0)
    assert speaker.speak("Hallo", "de", threading.Event()).ok
    assert engine.played == ["Hallo"] and engine.written == []


def test_without_audio_it_warns_once_and_writes_files_from_then_on(tmp_path):
    engine, log = FakeEngine(audio=False), ListLog()
    speaker = Speaker(engine, False, str(tmp_path), 0, log=log)
    results = [speaker.speak("Satz %d" % i, "de", threading.Event()) for i in range(3)]
    assert all(r.ok for r in results)
    assert len(log.warnings) == 1 and "no card" in log.warnings[0]
    assert engine.played == ["Satz 0"] and len(engine.written) == 3


def test_only_the_newest_files_are_kept(tmp_path):
    speaker = Speaker(FakeEngine(), True, str(tmp_path), 2)
    paths = [speaker.speak("x", "de", threading.Event()).wav_path for _ in range(5)]
    assert sorted(os.listdir(tmp_path)) == sorted(os.path.basename(p) for p in paths[-2:])


@pytest.mark.skipif(not os.path.exists("/usr/bin/espeak-ng"), reason="espeak-ng missing")
def test_real_espeak_without_sound_device_falls_back_to_files(tmp_path, monkeypatch):
    monkeypatch.setenv("PULSE_SERVER", "unix:%s/none" % tmp_path)
    monkeypatch.setenv("ALSA_CONFIG_PATH", str(tmp_path / "asound.conf"))
    (tmp_path / "asound.conf").write_text("")
    log = ListLog()
    speaker = Speaker(EspeakEngine({"de": "de"}, 160), False, str(tmp_path / "wav"), 0, log=log)
    first = speaker.speak("Hallo", "de", threading.Event())
    second = speaker.speak("Noch einmal", "de", threading.Event())
    assert first.ok and second.ok and first.duration > 0.2
    assert len(log.warnings) == 1 and len(os.listdir(tmp_path / "wav")) == 2
