# tests of the cli module
