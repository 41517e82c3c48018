"""Evolution: genomes (how robots are represented, varied and decoded), the GA, its run store and the
run files that describe whole experiments."""
