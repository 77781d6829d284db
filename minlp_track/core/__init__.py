"""The vocabulary every layer shares (layer 1): errors, input validation, method statuses,
safe file output, stop signals and the few constants the compiled kernels need. Imports nothing
else of the package."""
