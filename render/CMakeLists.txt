# pitch::render — filled in as the module is built.
