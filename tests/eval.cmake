# tests of the eval module
