// Filled by later issues; a static library needs one source file.
