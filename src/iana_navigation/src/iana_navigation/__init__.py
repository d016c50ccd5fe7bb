"""IANA Navigation (thesis 3.6): one interface in front of move_base and the explorers."""
