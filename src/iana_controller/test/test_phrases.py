import pytest

from iana_controller.phrases import PHRASE_KEYS, PhraseBook


def test_every_configured_language_has_every_phrase(config):
    assert set(config["phrases"]) == {"de", "en"}
    for language in config["phrases"]:
        book = PhraseBook(language, config["phrases"])
        assert book.say("greet_known", name="Ada")
        assert set(config["phrases"][language]) == set(PHRASE_KEYS)


def test_alternatives_are_used_in_turn(phrases):
    assert [phrases.say("greet_known", name="Ada") for _ in range(3)] == \
        ["Hallo Ada!", "Schön, dich zu sehen, Ada.", "Hallo Ada!"]


def test_names_are_inserted_as_text(phrases):
    assert phrases.say("goodbye_known", name="{name} {0}") == "Tschüss, {name} {0}!"


def test_bad_configurations_are_refused(config):
    table = {key: list(value) for key, value in config["phrases"]["de"].items()}
    with pytest.raises(ValueError, match="language"):
        PhraseBook("fr", config["phrases"])
    missing = dict(table)
    del missing["ask_name"]
    with pytest.raises(ValueError, match="ask_name"):
        PhraseBook("de", {"de": missing})
    wrong = dict(table, greet_unknown=["Hallo {name}"])
    with pytest.raises(ValueError, match="name"):
        PhraseBook("de", {"de": wrong})
    empty = dict(table, thank_name=[])
    with pytest.raises(ValueError, match="thank_name"):
        PhraseBook("de", {"de": empty})
