name: Bad
8.1 13.1
