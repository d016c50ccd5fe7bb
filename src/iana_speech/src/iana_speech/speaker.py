"""Plays utterances, or writes them as WAV files when muted or when there is no sound device."""
import glob
import logging
import os
import time

_LOG = logging.getLogger("iana_speech")


class Speaker:
    def __init__(self, engine, mute, wav_directory, max_wav_files, log=_LOG):
        """mute: write WAV files instead of playing; max_wav_files: newest files kept (0 = all)."""
        self.engine = engine
        self.mute = bool(mute)
        self.wav_directory = wav_directory
        self.max_wav_files = int(max_wav_files)
        self._log = log
        self._audio_failed = False
        self._count = 0
        self._session = time.strftime("%Y%m%d-%H%M%S")

    @property
    def writes_files(self):
        return self.mute or self._audio_failed

    def speak(self, text, language, cancel_event):
        if not self.writes_files:
            result = self.engine.play(text, language, cancel_event)
            if not result.audio_failed:
                return result
            # Robots without a sound card are normal (CI, a Kobuki without speakers): say so once.
            self._audio_failed = True
            self._log.warning("%s; writing utterances as WAV files to %s from now on"
                              % (result.message, self.wav_directory))
        return self._to_file(text, language, cancel_event)

    def _to_file(self, text, language, cancel_event):
        os.makedirs(self.wav_directory, exist_ok=True)
        self._count += 1
        path = os.path.join(self.wav_directory, "utterance_%s_%05d.wav" % (self._session, self._count))
        result = self.engine.to_wav(text, language, path, cancel_event)
        if result.ok:
            self._prune()
        return result

    def _prune(self):
        if self.max_wav_files <= 0:
            return
        files = sorted(glob.glob(os.path.join(self.wav_directory, "utterance_*.wav")))
        for old in files[:-self.max_wav_files]:
            try:
                os.unlink(old)
            except OSError as error:
                self._log.warning("could not remove %s: %s" % (old, error))
