# state: the face state, the plain value that flows from the timeline to the face rig.
yuz_add_module(state SOURCES face_state.cpp DEPS)
