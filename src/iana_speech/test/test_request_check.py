import pytest

from iana_speech.request_check import INVALID_TEXT, NONE, check_request

VOICES = {"de": "de", "en": "en-us"}


def check(text, language=""):
    return check_request(text, language, VOICES, "de", 500)


def test_valid_text_uses_the_default_language():
    assert check("Hallo Welt") == (NONE, "", "de")
    assert check("Hello", "en") == (NONE, "", "en")


def test_newlines_and_tabs_are_allowed():
    assert check("Zeile eins\nZeile\tzwei")[0] == NONE


@pytest.mark.parametrize("text", ["", "   ", "\n", "x" * 501, "Hallo\x00", "bell\x07", "esc\x1b[0m", "\ud800"])
def test_bad_text_is_rejected_with_a_reason(text):
    code, message, language = check(text)
    assert code == INVALID_TEXT and message and language is None


def test_unknown_language_is_rejected():
    code, message, _ = check("Bonjour", "fr")
    assert code == INVALID_TEXT and "fr" in message
