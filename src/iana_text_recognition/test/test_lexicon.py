"""Lexicon and room-number grammar: corrections the thesis asked for (section 5.7.4), and what must not change."""

import pytest

from iana_text_recognition.lexicon import Lexicon, RoomNumberGrammar, fold, levenshtein, load_word_list
from iana_text_recognition.text_recognition_config import DEFAULT_ROOM_PATTERNS

FHNW = (r'[0-9]\.[0-9][A-Z][0-9]{0,2}',)


def test_levenshtein():
    assert levenshtein('kitten', 'sitting') == 3
    assert levenshtein('', 'abc') == 3
    assert levenshtein('Weiß', 'WeiS') == 1


@pytest.mark.parametrize('read, expected', [
    ('5.2C', '5.2C'), ('5.2H12', '5.2H12'), (' 5. 2 C ', '5.2C'), ('5,2C', '5.2C'),
    ('S.2C', '5.2C'),      # S read for 5 in a digit position
    ('5.2H1Z', '5.2H12'),  # Z for 2
    ('5.28', '5.2B'),      # 8 for B in the letter position
    ('5.2c', '5.2C'),
])
def test_grammar_repairs_lookalikes(read, expected):
    assert RoomNumberGrammar(FHNW).parse(read) == expected


@pytest.mark.parametrize('read', ['', 'Hochschule', '52C', '5.2', '5.2CC12', 'S.ZC'])
def test_grammar_rejects_non_room_numbers(read):
    # 'S.ZC' needs two swaps; the default allows one, so noise does not become a room number.
    assert RoomNumberGrammar(FHNW).parse(read) is None


def test_grammar_finds_room_number_inside_a_line():
    grammar = RoomNumberGrammar(DEFAULT_ROOM_PATTERNS)
    assert grammar.find_in_line('32-069T TEL/DATA ROOM') == ('32-069T', 'TEL/DATA ROOM')
    assert grammar.find_in_line('E14- 102') == ('E14-102', '')
    assert grammar.find_in_line('Institut für 4D-Technologien') is None


def test_grammar_needs_a_pattern():
    with pytest.raises(ValueError):
        RoomNumberGrammar([])


def test_lexicon_restores_umlauts_sharp_s_and_spaces():
    lexicon = Lexicon(words=['Weiß', 'Schröder'],
                      phrases=['Hochschule für Technik FHNW', 'Institut für 4D-Technologien'])
    assert lexicon.correct_line('Institut für4D-Technologien') == 'Institut für 4D-Technologien'
    assert lexicon.correct_line('Hochschule fur Technik FHNw') == 'Hochschule für Technik FHNW'
    assert lexicon.correct_line('Peter WeiS') == 'Peter Weiß'
    assert lexicon.correct_line('Anna Schroder') == 'Anna Schröder'


def test_lexicon_leaves_unknown_words_and_ambiguity_alone():
    lexicon = Lexicon(words=['Büro', 'Hügli', 'Hügel'])
    assert lexicon.correct_line('Gößwein') == 'Gößwein'   # unknown surname passes unchanged
    assert lexicon.correct_line('Hügll') == 'Hügll'       # as close to Hügli as to Hügel: keep the reading
    assert lexicon.correct_line('Bur') == 'Bur'           # too short to correct safely
    assert lexicon.correct_line('büro') == 'Büro'         # exact up to case: lexicon spelling


def test_fold_matches_user_input():
    assert fold('Institut für 4D-Technologien') == fold('institut fur 4d-technologien')
    assert fold('Weiß') == 'weiss'


def test_load_word_list(tmp_path):
    path = tmp_path / 'words.txt'
    path.write_text('# comment\nWeiß\nHochschule für Technik FHNW  # phrase\n\n', encoding='utf-8')
    words, phrases = load_word_list(str(path))
    assert words == ['Weiß']
    assert phrases == ['Hochschule für Technik FHNW']
