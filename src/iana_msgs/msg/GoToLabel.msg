# User command: drive to the door whose sign carries this text (room number like "5.2C" or a name line).
string label                   # compared against MapLabel.text, case-insensitive, whitespace-normalised
