# The executables. Thin: all logic lives in core/ (and ui/ for the editor).
