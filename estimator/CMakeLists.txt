# Programs around the estimator core.
