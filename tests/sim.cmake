# tests of the sim module
