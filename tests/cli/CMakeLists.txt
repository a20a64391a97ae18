# CLI tests: registered below.
