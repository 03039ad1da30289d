# pitch::sim — filled in as the module is built.
