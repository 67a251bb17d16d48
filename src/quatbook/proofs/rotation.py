"""Chapter: rotation."""
