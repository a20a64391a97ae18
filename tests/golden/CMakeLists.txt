# Golden-image tests: registered below.
