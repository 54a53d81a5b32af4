# tests for learning
