"""The portrait painter's knowledge that ships with kbpaint, as YAML rule files (package data)."""
