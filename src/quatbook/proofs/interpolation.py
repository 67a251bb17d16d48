"""Chapter: interpolation."""
