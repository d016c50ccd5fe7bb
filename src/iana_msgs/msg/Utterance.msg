# Something IANA said (or would have said when muted).
std_msgs/Header header         # stamp when speaking started
string text                    # UTF-8
string language                # BCP 47 tag, e.g. "de", "en"
