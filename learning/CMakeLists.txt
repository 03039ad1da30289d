# pitch::learning — filled in as the module is built.
