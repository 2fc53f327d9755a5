"""A loaded JSBSim aircraft flying a case: the sandbox's XML, the case put in, the step loops, the probes."""
