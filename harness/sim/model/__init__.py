"""The aircraft as its files describe it: the model's XML, its profile, technique and calibration, no JSBSim run."""
