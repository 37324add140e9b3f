# tests/: integration suites; filled in below.
