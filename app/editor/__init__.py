"""The program editor: highlighter, code view, problems, completion (Qt)."""
