"""Parameter.ini: the lossless document, its typed values, and its validation."""
