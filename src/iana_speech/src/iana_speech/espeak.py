"""espeak-ng as a subprocess: an argument list and the text on stdin, never a shell.

The text never appears on the command line, so neither a shell nor espeak-ng's own option
parser can read anything in it as a command or an option (the original node ran
os.system("say " + text)).
"""
import os
import subprocess
import tempfile
import threading
import time
import wave
from dataclasses import dataclass


@dataclass(frozen=True)
class SpeakResult:
    ok: bool
    cancelled: bool = False
    message: str = ""
    duration: float = 0.0         # s of audio
    wav_path: str = ""            # set when the audio went to a file
    audio_failed: bool = False    # playback was asked for and the sound device failed


class EspeakEngine:
    def __init__(self, voices, rate_wpm, executable="espeak-ng", timeout_sec=60.0):
        """voices: {language tag: espeak-ng voice name}; rate_wpm: words per minute;
        timeout_sec: a single utterance taking longer is killed (a hung audio device)."""
        self.voices = dict(voices)
        self.rate_wpm = int(rate_wpm)
        self.executable = executable
        self.timeout_sec = float(timeout_sec)

    def argv(self, language, wav_path=None):
        command = [self.executable, "-v", self.voices[language], "-s", str(self.rate_wpm), "-b", "1", "--stdin"]
        if wav_path:
            command += ["-w", wav_path]
        return command

    def voice_problem(self, language):
        """None if espeak-ng can speak language's voice, else its complaint (checked with -q: no sound)."""
        code, stderr, _, _ = self._run(self.argv(language) + ["-q"], "a", threading.Event())
        if code == 0:
            return None
        return "voice %r for %r: %s" % (self.voices[language], language, " ".join(stderr.split()) or code)

    def to_wav(self, text, language, wav_path, cancel_event):
        """Synthesises into wav_path (written to a temporary name first, so no half file is left)."""
        directory = os.path.dirname(os.path.abspath(wav_path))
        fd, partial = tempfile.mkstemp(suffix=".wav.part", dir=directory)
        os.close(fd)
        try:
            code, stderr, cancelled, took = self._run(self.argv(language, partial), text, cancel_event)
            if cancelled:
                return SpeakResult(False, cancelled=True, message="cancelled")
            if code != 0:
                return SpeakResult(False, message="espeak-ng exited with %s: %s" % (code, stderr.strip()[:200]))
            duration = wav_duration(partial)
            os.replace(partial, wav_path)
            return SpeakResult(True, duration=duration, wav_path=wav_path)
        finally:
            if os.path.exists(partial):
                os.unlink(partial)

    def play(self, text, language, cancel_event):
        code, stderr, cancelled, took = self._run(self.argv(language), text, cancel_event)
        if cancelled:
            return SpeakResult(False, cancelled=True, message="cancelled", duration=took)
        # espeak-ng exits 0 even when ALSA finds no card; its stderr tells.
        if code != 0 or "error" in stderr.lower():
            return SpeakResult(False, message="audio output failed: %s" % " ".join(stderr.split())[:300],
                               audio_failed=True)
        return SpeakResult(True, duration=took)

    def _run(self, argv, text, cancel_event):
        """Returns (exit code or None, stderr text, cancelled, seconds)."""
        started = time.monotonic()
        try:
            with tempfile.TemporaryFile() as errors:
                # stderr to a file: a chatty audio backend cannot fill a pipe and stall espeak-ng.
                process = subprocess.Popen(argv, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=errors,
                                           shell=False, close_fds=True)
                try:
                    process.stdin.write(text.encode("utf-8"))
                    process.stdin.close()
                except BrokenPipeError:
                    pass
                code = None
                while code is None:
                    if cancel_event.is_set() or time.monotonic() - started > self.timeout_sec:
                        process.kill()
                        process.wait()
                        if cancel_event.is_set():
                            return None, "", True, time.monotonic() - started
                        return None, "timed out after %.0f s" % self.timeout_sec, False, time.monotonic() - started
                    try:
                        code = process.wait(timeout=0.05)
                    except subprocess.TimeoutExpired:
                        pass
                errors.seek(0)
                return code, errors.read().decode("utf-8", "replace"), False, time.monotonic() - started
        except OSError as error:  # espeak-ng missing or not executable
            return None, str(error), False, time.monotonic() - started


def wav_duration(path):
    with wave.open(path, "rb") as wav:
        return wav.getnframes() / float(wav.getframerate())
