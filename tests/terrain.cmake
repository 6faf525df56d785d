# tests of the terrain module
