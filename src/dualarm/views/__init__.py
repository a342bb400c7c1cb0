"""Views: figures, drawings, widgets and the 3D scene. They import the core, never the other way."""
