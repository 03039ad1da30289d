# pitch::worlds — filled in as the module is built.
