# speech_node: loaded by launch/speech.launch into the node's private namespace.

# BCP 47 tag -> espeak-ng voice (`espeak-ng --voices` lists them; the mbrola voices need
# extra Debian packages, the built-in ones below come with espeak-ng-data).
voices:
  de: de
  en: en-us

# Language of a Say goal whose language is empty; the thesis robot spoke German.
default_language: de

# words per minute; espeak-ng's default of 175 is hard to follow through a small robot speaker.
rate_wpm: 160

# true: write each utterance as a WAV file to wav_directory instead of playing it (CI,
# machines without audio). Without a sound device, playing falls back to files by itself.
mute: false

# Where WAV files go; empty = $ROS_HOME/iana_speech (ROS_HOME defaults to ~/.ros).
wav_directory: ""

# Newest WAV files kept (0 = keep all); at ~100 kB per sentence 200 files are ~20 MB.
max_wav_files: 200

# characters; the longest phrase IANA says is ~80, this leaves room for names and labels
# while a runaway text cannot occupy the speaker for minutes.
max_text_length: 500

# Goals waiting behind the one being spoken; more are rejected (a flood is a bug upstream).
max_queued: 20

# s. A single utterance taking longer is killed: a hung audio device must not block the queue.
utterance_timeout_sec: 60.0

# The program run as an argument list (never through a shell).
executable: espeak-ng
