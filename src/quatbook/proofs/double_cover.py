"""Chapter: double_cover."""
