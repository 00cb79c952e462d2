# The demo game arrives with the demo issue (engine + Dear ImGui overlay).
# Until then `tools/freecut demo` explains what exists.
