# expect: (top): nested deeper than 32 levels at line 37, column 65
# the same limit for block mappings, where a collection starts at its first key
name: deepblock
links: [{joint: revolute}]
base:
  k:
    k:
      k:
        k:
          k:
            k:
              k:
                k:
                  k:
                    k:
                      k:
                        k:
                          k:
                            k:
                              k:
                                k:
                                  k:
                                    k:
                                      k:
                                        k:
                                          k:
                                            k:
                                              k:
                                                k:
                                                  k:
                                                    k:
                                                      k:
                                                        k:
                                                          k:
                                                            k:
                                                              k:
                                                                k:
                                                                  k:
                                                                    k:
                                                                      k:
                                                                        k:
                                                                          k:
                                                                            k:
                                                                              k:
                                                                                k: 1
