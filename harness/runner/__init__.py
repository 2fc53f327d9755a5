"""Flying many cases: what a worker loads and flies (``worker``), the local and Dask executors, the
report's flight plan and the cache of its flights, and batches of cases."""
