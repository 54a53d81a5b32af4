# tests for controllers
