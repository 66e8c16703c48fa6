# kg::viz (PNG plots with cairo) -- placeholder until written
