# The name a user typed in the UI for a person IANA asked about.
uint32 person_id               # id from UnknownPersonEntered.person_id
string name                    # 1..64 printable characters
