"""Fixtures of the scene tests: off-screen rendering through EGL."""

import os

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
