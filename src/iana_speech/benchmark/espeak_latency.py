#!/usr/bin/env python3
"""Prints how long espeak-ng takes to synthesise IANA's phrases into WAV files (real-time factor).

Run: python3 src/iana_speech/benchmark/espeak_latency.py
"""
import os
import statistics
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "src"))

from iana_speech.espeak import EspeakEngine  # noqa: E402

TEXTS = [
    ("de", "Hallo Ada!"),
    ("de", "Wie heisst du? Bitte gib deinen Namen auf dem Bildschirm ein."),
    ("en", "What is your name? Please type it on the screen."),
    ("de", "Eins zwei drei vier fünf sechs sieben acht. " * 10),
]


def main(repeats=10):
    engine = EspeakEngine({"de": "de", "en": "en-us"}, rate_wpm=160)
    print("lang  chars  audio_s  synth_median_ms  synth_max_ms  realtime_factor")
    with tempfile.TemporaryDirectory() as directory:
        for language, text in TEXTS:
            times, audio = [], 0.0
            for index in range(repeats):
                path = os.path.join(directory, "b%d.wav" % index)
                started = time.perf_counter()
                result = engine.to_wav(text, language, path, threading.Event())
                times.append(time.perf_counter() - started)
                assert result.ok, result.message
                audio = result.duration
            median = statistics.median(times)
            print("%4s  %5d  %7.2f  %15.1f  %12.1f  %15.1f" % (language, len(text), audio, median * 1e3,
                                                               max(times) * 1e3, audio / median))


if __name__ == "__main__":
    main()
