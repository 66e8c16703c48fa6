# kg::models -- placeholder until written
