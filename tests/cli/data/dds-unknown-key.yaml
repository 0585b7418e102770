dds:
  vendor: fastdds
  domian_id: 3
