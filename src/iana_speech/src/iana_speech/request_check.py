"""Checks of a Say request; the codes equal iana_msgs/SayResult's constants."""
import unicodedata

NONE = 0
INVALID_TEXT = 1
ENGINE_FAILED = 2
PREEMPTED = 3

# Whitespace that espeak-ng treats as a pause; every other control character is rejected.
_ALLOWED_CONTROL = {"\n", "\t"}


def check_request(text, language, voices, default_language, max_length):
    """Returns (code, message, language): NONE with the language to use, or INVALID_TEXT and why."""
    if not isinstance(text, str) or not text.strip():
        return INVALID_TEXT, "text is empty", None
    if len(text) > max_length:
        return INVALID_TEXT, "text has %d characters, at most %d are allowed" % (len(text), max_length), None
    for character in text:
        if character not in _ALLOWED_CONTROL and unicodedata.category(character) in ("Cc", "Cs", "Co", "Cn"):
            return INVALID_TEXT, "text contains the control character U+%04X" % ord(character), None
    language = language or default_language
    if language not in voices:
        return INVALID_TEXT, "no voice for language %r (have %s)" % (language, ", ".join(sorted(voices))), None
    return NONE, "", language
