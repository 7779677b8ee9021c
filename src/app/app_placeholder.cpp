// replaced as commands land
