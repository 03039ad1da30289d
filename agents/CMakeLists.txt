# pitch::agents — filled in as the module is built.
