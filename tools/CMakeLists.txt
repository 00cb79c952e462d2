# Command-line tools. Each is one executable; tools/freecut (the script) runs them.
