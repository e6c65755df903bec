"""The controller's program language: lexer, parser, checker, interpreter. No Qt."""
