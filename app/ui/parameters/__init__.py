"""The parameter file as a workspace document: the form, the raw text, the tabs and the controller dialogs."""
