"""Command-line tools of f16_design."""
