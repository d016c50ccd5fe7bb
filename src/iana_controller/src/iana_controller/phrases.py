"""What IANA says, per language, loaded from the node's yaml (no sentences in code)."""
import string

# key -> placeholders each phrase of that key may use
PHRASE_KEYS = {
    "greet_known": {"name"},
    "greet_unknown": set(),
    "ask_name": set(),
    "thank_name": {"name"},
    "goodbye_known": {"name"},
    "goodbye_unknown": set(),
    "unknown_label": {"label"},
}


class PhraseBook:
    """Alternatives of a key are used in turn, so IANA does not repeat itself to the same visitor."""

    def __init__(self, language, phrases):
        """language: BCP 47 tag (a key of phrases); phrases: {language: {key: [template, ...]}}."""
        if language not in phrases:
            raise ValueError("no phrases for language %r (have %s)" % (language, sorted(phrases)))
        table = phrases[language]
        for key, allowed in PHRASE_KEYS.items():
            templates = table.get(key)
            if not templates or not all(isinstance(t, str) and t.strip() for t in templates):
                raise ValueError("phrases[%s][%s] must be a non-empty list of texts" % (language, key))
            for template in templates:
                used = {field for _, field, _, _ in string.Formatter().parse(template) if field is not None}
                if not used <= allowed:
                    raise ValueError("phrase %r uses %s; allowed: %s"
                                     % (template, sorted(used - allowed), sorted(allowed)))
        self.language = language
        self._table = {key: list(table[key]) for key in PHRASE_KEYS}
        self._turn = {key: 0 for key in PHRASE_KEYS}

    def say(self, key, **values):
        templates = self._table[key]
        template = templates[self._turn[key] % len(templates)]
        self._turn[key] += 1
        # Values are inserted as data: a name like "{x}" is not parsed again.
        return template.format(**values)
