# controller_node: loaded by launch/controller.launch into the node's private namespace.

# Hz. The thesis' controller updated at 60 Hz; tasks here only poll action states and
# timers, for which 10 Hz reacts within 0.1 s and leaves the shared CPU to SLAM.
update_rate: 10.0

# s. How long a goal may wait for its action server (not started yet, or died) before the
# task fails and the next task runs; navigation servers answer within 1-2 s once up.
server_timeout_sec: 5.0

# s of running time GetToKnow waits for a typed name after asking; the UI dialog is
# closed earlier if the person leaves, so this only ends a dialog nobody answers.
name_timeout_sec: 60.0

# s. How long one add_person service call may take (wait for the service + the call).
person_store_timeout_sec: 5.0

# BCP 47 tag of the language IANA speaks; must be a key of `phrases` and a language of
# iana_speech's voices. The thesis robot spoke German.
language: de

# What IANA says. Each key is a list of alternatives used in turn. Placeholders:
# {name} in greet_known, thank_name, goodbye_known; {label} in unknown_label.
phrases:
  de:
    greet_known: ["Hallo {name}!", "Schön, dich zu sehen, {name}."]
    greet_unknown: ["Hallo! Wir kennen uns noch nicht."]
    ask_name: ["Wie heisst du? Bitte gib deinen Namen auf dem Bildschirm ein."]
    thank_name: ["Freut mich, {name}!"]
    goodbye_known: ["Tschüss, {name}!"]
    goodbye_unknown: ["Auf Wiedersehen!"]
    unknown_label: ["Ich kenne keinen Ort namens {label}."]
  en:
    greet_known: ["Hello {name}!", "Nice to see you, {name}."]
    greet_unknown: ["Hello! We have not met yet."]
    ask_name: ["What is your name? Please type it on the screen."]
    thank_name: ["Nice to meet you, {name}!"]
    goodbye_known: ["Goodbye, {name}!"]
    goodbye_unknown: ["Bye bye!"]
    unknown_label: ["I do not know a place called {label}."]

# Door signs (iana_text_recognition's sign_viewpoints): while exploring, drive to each viewpoint
# once so the forward zoom camera can read the sign, then explore on. false: never detour.
read_signs_while_exploring: true

# s at the viewpoint at most before giving up on a sign; the text node needs a few sharp zoom
# frames (OCR of one frame takes ~1 s on this CPU), and a sign it reads ends the wait earlier.
# With sign_read_frames this is only the cap (no text node running, or one starved of CPU).
sign_dwell_sec: 12.0

# OCR results (texts_in_image) of frames taken at the viewpoint before ReadSign gives up on the
# sign; 0 = wait sign_dwell_sec. Counted, not timed: under load the text node reads fewer frames
# a second, and the 6 s wait of issue 9's full-stack runs then saw one frame or two. 3: the
# door-sign mapper keeps a name line read twice, and one of three frames is often blurred.
sign_read_frames: 3

# m. Viewpoints closer than this are one viewpoint (a sign re-estimated from new views moves
# its viewpoint by centimetres; it must not cause a second detour).
sign_viewpoint_radius: 0.5

# ReadSigns of one viewpoint in all. A viewpoint that had its ReadSign, left the list and came
# back is read again (text recognition re-offers a sign it read only once); the cap keeps a
# flickering list from sending the robot back forever.
sign_max_reads: 3
